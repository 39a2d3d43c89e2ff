// The experiment format: its schema read from YAML into a checked devo::experiment::Experiment,
// every problem a diagnostic at the node that has it (docs/experiments.md is its reference).
#include "experiment/experiment.h"

#include "experiment/yaml_reader.h"
#include "runtime/sim/robot_model.h"
#include "support/source.h"
#include "support/suggest.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <span>
#include <sstream>
#include <tuple>

namespace devo::experiment {

using namespace sim; // the world the experiments run in

std::int64_t Experiment::robot_count() const {
    std::int64_t total = 0;
    for (const RobotGroup& group : robots) {
        total += group.count;
    }
    return total;
}

std::int64_t Experiment::robots_of_role(const std::string& role) const {
    std::int64_t total = 0;
    for (const RobotGroup& group : robots) {
        total += group.role == role ? group.count : 0;
    }
    return total;
}

namespace {

// Beyond these a file is certainly a mistake, and the checks below stay cheap.
constexpr std::int64_t max_robots = 100000;
constexpr std::int64_t max_steps = 1000000000;
constexpr std::int64_t max_seeds = 100000;
constexpr std::size_t max_overlap_checks = 5000; // fixed positions compared pairwise

std::string show(Point2 p) {
    return fmt::format("({}, {})", p.x, p.y);
}

class Reader : public YamlReader {
  public:
    using YamlReader::YamlReader;

    Experiment experiment(const YAML::Node& root);

  private:
    std::optional<Point2> point(const Item& item);
    std::optional<Interval> interval(const Item& item);
    void read_header(const MapView& top, Experiment& e);
    void read_params(const Field& field, Experiment& e);
    void read_robot(const Field& field, Experiment& e);
    bool read_preset(const Item& item, Experiment& e);
    void read_arena(const Field& field, Experiment& e);
    void read_robots(const Field& field, Experiment& e);
    std::optional<RobotGroup> read_group(const Item& item);
    std::optional<Placement> read_placement(const Item& item, std::optional<std::int64_t>& count);
    std::optional<Placement> read_central_periphery(const MapView& place);
    void read_neighbourhood(const Field* field, Experiment& e);
    void read_overseer(const Field& field, Experiment& e);
    std::optional<QuietTimer> read_timer(const MapView& map);
    std::optional<QuietEvent> read_event(const Item& item);
    std::optional<OverseerEvent> event_kind(const Item& item);
    bool read_names(const Item& item, std::vector<std::string>& names,
                    std::vector<Location>& locations);
    std::optional<std::vector<std::uint64_t>> read_seeds(const Item& item);
    void read_expectations(const Field& field, Experiment& e);
    std::optional<Expectation> read_expectation(const Item& item, const Experiment& e);
    std::optional<StructureExpectation> read_structure(const Item& item);
    std::optional<ChainShape> read_chain(const MapView& structure);
    std::optional<Legs> read_legs(const Item& item, std::int64_t chain_length);
    std::optional<TreeShape> read_tree(const Field& field);
    void read_counts(const Item& item, CountExpectations& counts);
    void read_groups(const Item& item, Expectation& x);
    std::optional<ShapeCheck> read_shape_check(const Item& item, const Expectation& x);
    std::optional<std::string> group_name(const Item& item, const Expectation& x);
    std::optional<std::string> slot_name(const Item& item);
    std::optional<CountRange> count_range(const Item& item);

    void check_placements(const Experiment& e);
    void check_fits(const RobotGroup& group, const Experiment& e);
    void check_density(const RobotGroup& group, const Experiment& e);
    void check_overlaps(const Experiment& e);
    void check_expectation(const Expectation& x, const Experiment& e);
    void check_structure(const StructureExpectation& s, const Expectation& x, const Experiment& e);
    void check_settling(const Expectation& x, const Experiment& e);

    // Checks across sections run only on sections that loaded cleanly, so that one mistake
    // does not cascade into reports about its consequences.
    bool world_known_ = true;  // robot, arena
    bool robots_known_ = true; // robots
    bool seeds_known_ = true;
};

std::optional<Point2> Reader::point(const Item& item) {
    if (!item.node.IsSequence() || item.node.size() != 2) {
        wrong_type(item, "a point [x, y]");
        return std::nullopt;
    }
    auto items = list(item, "a point [x, y]");
    auto x = number((*items)[0]);
    auto y = number((*items)[1]);
    if (!x || !y) {
        return std::nullopt;
    }
    return Point2{*x, *y};
}

std::optional<Interval> Reader::interval(const Item& item) {
    if (!item.node.IsSequence() || item.node.size() != 2) {
        wrong_type(item, "a range [low, high]");
        return std::nullopt;
    }
    auto items = list(item, "a range [low, high]");
    auto low = number((*items)[0]);
    auto high = number((*items)[1]);
    if (!low || !high) {
        return std::nullopt;
    }
    if (*low > *high) {
        error(where(item), "out-of-range", "the range {} is empty: [{}, {}] has low > high",
              item.what, *low, *high);
        return std::nullopt;
    }
    return Interval{*low, *high};
}

constexpr KeyHint top_hints[] = {
    {"seed", "did you mean 'seeds'?"},
};

Experiment Reader::experiment(const YAML::Node& root) {
    Experiment e;
    auto top = map({root, {1, 1}, "the experiment"}, "the experiment",
                   {"experiment", "genome", "params", "robots", "robot", "arena", "neighbourhood",
                    "overseer", "steps", "seeds", "expect"},
                   top_hints);
    if (!top) {
        return e;
    }
    require(*top, "an experiment", {"experiment", "genome", "robots", "steps"});
    read_header(*top, e);
    if (const Field* f = top->get("params")) {
        read_params(*f, e);
    }
    std::size_t before = errors();
    if (const Field* f = top->get("robot")) {
        read_robot(*f, e);
    }
    if (const Field* f = top->get("arena")) {
        read_arena(*f, e);
    }
    world_known_ = errors() == before;
    before = errors();
    if (const Field* f = top->get("robots")) {
        read_robots(*f, e);
    }
    robots_known_ = errors() == before && top->has("robots");
    read_neighbourhood(top->get("neighbourhood"), e);
    if (const Field* f = top->get("steps")) {
        e.steps = integer_in(f->item(), 1, max_steps).value_or(0);
    }
    if (const Field* f = top->get("seeds")) {
        auto seeds = read_seeds(f->item());
        seeds_known_ = seeds.has_value();
        e.seeds = seeds.value_or(std::vector<std::uint64_t>{1});
    }
    if (const Field* f = top->get("overseer")) {
        read_overseer(*f, e);
    }
    if (world_known_ && robots_known_) {
        check_placements(e);
    }
    if (const Field* f = top->get("expect")) {
        read_expectations(*f, e);
    }
    return e;
}

void Reader::read_header(const MapView& top, Experiment& e) {
    if (const Field* f = top.get("experiment")) {
        auto text = scalar_text(f->item(), "the experiment's name");
        bool ok = text && !text->empty() && std::all_of(text->begin(), text->end(), [](char c) {
                      return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                             c == '.';
                  });
        if (text && !ok) {
            error(where(f->item()), "wrong-type",
                  "an experiment's name is letters, digits, '-', '_' and '.'; found {}",
                  describe(f->value));
        }
        e.name = ok ? *text : "";
    }
    if (const Field* f = top.get("genome")) {
        auto text = scalar_text(f->item(), "a genome file's path");
        if (text && text->empty()) {
            error(where(f->item()), "missing-value", "'genome' is empty; expected a path");
        } else if (text) {
            e.genome = *text;
            e.genome_location = where(f->item());
            std::filesystem::path base = std::filesystem::path(source_.name()).parent_path();
            e.genome_path = (base / *text).lexically_normal().string();
        }
    }
}

void Reader::read_params(const Field& field, Experiment& e) {
    if (!field.value.IsMap()) {
        wrong_type(field.item(), "a map of parameter values");
        return;
    }
    std::set<std::string> seen;
    for (const auto& entry : field.value) {
        Item key{entry.first, field.key_location, "a parameter's name"};
        auto param_name = name(key);
        if (!param_name) {
            continue;
        }
        Location name_location = where(key);
        if (!seen.insert(*param_name).second) {
            error(name_location, "duplicate-key", "parameter '{}' is set twice", *param_name);
            continue;
        }
        Item value{entry.second, name_location, fmt::format("parameter '{}'", *param_name)};
        const YAML::Node& node = entry.second;
        bool plain = node.IsScalar() && node.Tag() != "!";
        ParamValue param{*param_name, std::int64_t{0}, name_location, where(value)};
        if (plain && looks_integer(node.Scalar())) {
            auto n = integer(value);
            if (!n) {
                continue;
            }
            param.value = *n;
        } else if (plain && looks_real(node.Scalar())) {
            auto x = number(value);
            if (!x) {
                continue;
            }
            param.value = *x;
        } else if (plain && (node.Scalar() == "true" || node.Scalar() == "false" ||
                             node.Scalar() == "True" || node.Scalar() == "False" ||
                             node.Scalar() == "TRUE" || node.Scalar() == "FALSE")) {
            param.value = *boolean(value);
        } else {
            wrong_type(value, "a number or true/false");
            continue;
        }
        e.params.push_back(std::move(param));
    }
}

// `thesis`, or `{ preset: thesis, diameter: 0.6 }`.
void Reader::read_robot(const Field& field, Experiment& e) {
    if (!field.value.IsMap()) {
        read_preset(field.item(), e);
        return;
    }
    auto view = map(field.item(), "'robot'", {"preset", "diameter"});
    if (!view) {
        return;
    }
    require(*view, "'robot'", {"preset"});
    const Field* preset = view->get("preset");
    if (!preset || !read_preset(preset->item(), e)) {
        return;
    }
    e.robot.diameter = read_key<double>(*view, "diameter", [&](const Item& i) {
                           return positive(i);
                       }).value_or(e.robot.diameter);
}

bool Reader::read_preset(const Item& item, Experiment& e) {
    auto text = scalar_text(item, "a robot preset (thesis or psiswarm)");
    if (!text) {
        return false;
    }
    if (const RobotModel* model = find_robot_model(std::string(*text))) {
        e.robot = {model->name, 2 * model->radius, where(item)};
        return true;
    }
    std::vector<std::string> models = robot_model_names();
    std::vector<std::string_view> names(models.begin(), models.end());
    error(where(item), "unknown-value", "unknown robot preset '{}'{}", *text,
          did_you_mean_or_expected(*text, names));
    return false;
}

void Reader::read_arena(const Field& field, Experiment& e) {
    auto view = map(field.item(), "'arena'", {"width", "height"});
    if (!view) {
        return;
    }
    require(*view, "'arena'", {"width", "height"});
    auto read = [&](const Item& i) { return positive(i); };
    e.arena.width = read_key<double>(*view, "width", read).value_or(e.arena.width);
    e.arena.height = read_key<double>(*view, "height", read).value_or(e.arena.height);
}

// ---- Robots and their placement

void Reader::read_robots(const Field& field, Experiment& e) {
    auto groups = list(field.item(), "a list of robot groups");
    if (!groups) {
        return;
    }
    if (groups->empty()) {
        error(where(field.item()), "out-of-range",
              "'robots' is empty; an experiment needs "
              "at least one robot");
    }
    for (const Item& item : *groups) {
        if (auto group = read_group(item)) {
            e.robots.push_back(std::move(*group));
        }
    }
    if (e.robot_count() > max_robots) {
        error(where(field.item()), "out-of-range", "{} robots in all; at most {} are allowed",
              e.robot_count(), max_robots);
    }
}

std::optional<RobotGroup> Reader::read_group(const Item& item) {
    auto view = map(item, "a robot group", {"role", "count", "place"});
    if (!view) {
        return std::nullopt;
    }
    require(*view, "a robot group", {"role", "place"});
    RobotGroup group;
    group.location = view->location;
    auto role = read_key<std::string>(*view, "role", [&](const Item& i) { return name(i); });
    std::optional<std::int64_t> count = read_key<std::int64_t>(
        *view, "count", [&](const Item& i) { return integer_in(i, 1, max_robots); });
    bool count_ok = count.has_value() || !view->has("count");
    std::optional<Placement> place;
    if (const Field* f = view->get("place")) {
        place = read_placement(f->item(), count);
    }
    bool misspelt =
        std::any_of(view->unknown.begin(), view->unknown.end(),
                    [](const std::string& wrong) { return edit_distance(wrong, "count") <= 2; });
    if (!count && count_ok && place && !misspelt) {
        error(view->location, "missing-key",
              "a robot group needs 'count' (only 'at' "
              "placements may leave it out)");
    }
    if (!role || !count || !place) {
        return std::nullopt;
    }
    group.role = *role;
    group.role_location = where(view->get("role")->item());
    group.place_location = where(view->get("place")->item());
    group.count = *count;
    group.place = std::move(*place);
    return group;
}

// `count` is the group's, if given; an `at` list sets it when it was left out.
std::optional<Placement> Reader::read_placement(const Item& item,
                                                std::optional<std::int64_t>& count) {
    auto view = map(item, "a placement", {"uniform", "central", "periphery", "grid", "at"});
    if (!view) {
        return std::nullopt;
    }
    std::vector<const Field*> given;
    for (const Field& f : view->fields) {
        given.push_back(&f);
    }
    bool ring_pair = given.size() == 2 && view->has("central") && view->has("periphery");
    if (given.empty()) {
        if (view->unknown.empty()) {
            error(view->location, "missing-key",
                  "a placement needs one of 'uniform', 'central', 'periphery', 'grid' or 'at'");
        }
        return std::nullopt;
    }
    if (given.size() > 1 && !ring_pair) {
        error(given[1]->key_location, "conflicting-keys",
              "a placement is one of 'uniform', 'central', 'periphery', 'grid' or 'at' "
              "(or 'central' with 'periphery'); found both '{}' and '{}'",
              given[0]->key, given[1]->key);
        return std::nullopt;
    }
    const Field& kind = *given[0];
    if (kind.key == "central" || kind.key == "periphery") {
        return read_central_periphery(*view);
    }
    if (kind.key == "uniform") {
        auto area = map(kind.item(), "'uniform'", {"x", "y"});
        if (!area) {
            return std::nullopt;
        }
        require(*area, "'uniform'", {"x", "y"});
        auto read = [&](const Item& i) { return interval(i); };
        auto x = read_key<Interval>(*area, "x", read);
        auto y = read_key<Interval>(*area, "y", read);
        if (!x || !y) {
            return std::nullopt;
        }
        return UniformPlacement{*x, *y};
    }
    if (kind.key == "grid") {
        auto grid = map(kind.item(), "'grid'", {"origin", "spacing", "columns"});
        if (!grid) {
            return std::nullopt;
        }
        require(*grid, "'grid'", {"origin", "spacing", "columns"});
        auto origin = read_key<Point2>(*grid, "origin", [&](const Item& i) { return point(i); });
        auto spacing =
            read_key<double>(*grid, "spacing", [&](const Item& i) { return positive(i); });
        auto columns = read_key<std::int64_t>(
            *grid, "columns", [&](const Item& i) { return integer_in(i, 1, max_robots); });
        if (!origin || !spacing || !columns) {
            return std::nullopt;
        }
        return GridPlacement{*origin, *spacing, *columns};
    }
    auto points = list(kind.item(), "a list of points [[x, y], ...]");
    if (!points) {
        return std::nullopt;
    }
    FixedPlacement fixed;
    bool ok = true;
    for (const Item& p : *points) {
        auto q = point(p);
        ok = ok && q.has_value();
        fixed.points.push_back(q.value_or(Point2{}));
        fixed.locations.push_back(where(p));
    }
    auto given_points = static_cast<std::int64_t>(fixed.points.size());
    if (given_points == 0) {
        error(where(kind.item()), "out-of-range", "'at' lists no positions");
        return std::nullopt;
    }
    if (count && *count != given_points) {
        error(where(kind.item()), "count-mismatch",
              "'at' lists {} position{} but the group's count is {}", given_points,
              given_points == 1 ? "" : "s", *count);
        return std::nullopt;
    }
    count = given_points;
    if (!ok) {
        return std::nullopt;
    }
    return fixed;
}

// A disc (`central`), a ring (`periphery`), or the ring around a given central area (both:
// the ring's inner edge defaults to the central radius).
std::optional<Placement> Reader::read_central_periphery(const MapView& place) {
    std::optional<CentralPlacement> disc;
    if (const Field* f = place.get("central")) {
        auto view = map(f->item(), "'central'", {"radius", "center"});
        if (!view) {
            return std::nullopt;
        }
        require(*view, "'central'", {"radius"});
        auto radius = read_key<double>(*view, "radius", [&](const Item& i) { return positive(i); });
        auto center = read_key<Point2>(*view, "center", [&](const Item& i) { return point(i); });
        if (!radius || (view->has("center") && !center)) {
            return std::nullopt;
        }
        disc = CentralPlacement{center.value_or(Point2{}), *radius};
    }
    const Field* f = place.get("periphery");
    if (!f) {
        return *disc;
    }
    auto view = map(f->item(), "'periphery'", {"inner", "outer", "center"});
    if (!view) {
        return std::nullopt;
    }
    require(*view, "'periphery'", disc ? Keys{"outer"} : Keys{"inner", "outer"});
    auto read = [&](const Item& i) { return non_negative(i); };
    auto inner = read_key<double>(*view, "inner", read);
    auto outer = read_key<double>(*view, "outer", read);
    auto center = read_key<Point2>(*view, "center", [&](const Item& i) { return point(i); });
    if ((!inner && (view->has("inner") || !disc)) || !outer || (view->has("center") && !center)) {
        return std::nullopt;
    }
    PeripheryPlacement ring{center.value_or(disc ? disc->center : Point2{}),
                            inner.value_or(disc ? disc->radius : 0), *outer};
    if (ring.inner >= ring.outer) {
        error(where(view->get("outer")->item()), "out-of-range",
              "the periphery's outer radius ({}) must exceed its inner radius ({})", ring.outer,
              ring.inner);
        return std::nullopt;
    }
    if (disc && view->has("center") &&
        (ring.center.x != disc->center.x || ring.center.y != disc->center.y)) {
        error(where(view->get("center")->item()), "conflicting-keys",
              "the periphery's center {} differs from its central area's {}", show(ring.center),
              show(disc->center));
        return std::nullopt;
    }
    if (disc && ring.inner < disc->radius) {
        warning(where(view->get("inner")->item()), "periphery-overlaps-centre",
                "the periphery starts at {}, inside the central area (radius {})", ring.inner,
                disc->radius);
    }
    return ring;
}

// ---- The world

void Reader::read_neighbourhood(const Field* field, Experiment& e) {
    e.neighbourhood.cutoff = sim::default_cutoff_diameters * e.robot.diameter;
    if (!field) {
        return;
    }
    auto view = map(field->item(), "'neighbourhood'", {"model", "cutoff", "refresh", "linked"});
    if (!view) {
        return;
    }
    if (const Field* model = view->get("model")) {
        constexpr std::string_view models[] = {"delaunay", "unit_disk"};
        auto text = scalar_text(model->item(), "a neighbourhood model (delaunay or unit_disk)");
        if (text && *text == "delaunay") {
            e.neighbourhood.model = sim::NeighbourhoodModel::TrimmedDelaunay;
        } else if (text && *text == "unit_disk") {
            e.neighbourhood.model = sim::NeighbourhoodModel::UnitDisk;
        } else if (text) {
            error(where(model->item()), "unknown-value", "unknown neighbourhood model '{}'{}",
                  *text, did_you_mean_or_expected(*text, models));
        }
    }
    if (auto cutoff =
            read_key<double>(*view, "cutoff", [&](const Item& i) { return positive(i); })) {
        e.neighbourhood.cutoff = *cutoff;
        if (*cutoff < e.robot.diameter) {
            warning(where(view->get("cutoff")->item()), "cutoff-below-diameter",
                    "the cutoff {} is less than a robot's diameter ({}): no two robots can "
                    "ever be neighbours",
                    *cutoff, e.robot.diameter);
        }
    }
    e.neighbourhood.refresh = read_key<std::int64_t>(*view, "refresh", [&](const Item& i) {
                                  return integer_in(i, 1, max_steps);
                              }).value_or(1);
    if (const Field* linked = view->get("linked")) {
        constexpr std::string_view choices[] = {"always", "graph"};
        auto text =
            scalar_text(linked->item(), "when linked robots are neighbours (always or graph)");
        if (text && *text == "always") {
            e.neighbourhood.linked_always = true;
        } else if (text && *text == "graph") {
            e.neighbourhood.linked_always = false;
        } else if (text) {
            error(where(linked->item()), "unknown-value", "unknown 'linked' setting '{}'{}", *text,
                  did_you_mean_or_expected(*text, choices));
        }
    }
}

// ---- The overseer

constexpr KeyHint end_hints[] = {
    {"limit", "the run's length is the top-level 'steps'"},
};

void Reader::read_overseer(const Field& field, Experiment& e) {
    auto view = map(field.item(), "'overseer'", {"phases", "end"});
    if (!view) {
        return;
    }
    if (const Field* f = view->get("phases")) {
        auto items = list(f->item(), "a list of phase changes");
        for (const Item& item : items.value_or(std::vector<Item>{})) {
            auto change = map(item, "a phase change", {"phase", "after_quiet", "quiet_on"});
            if (!change) {
                continue;
            }
            require(*change, "a phase change", {"phase", "after_quiet"});
            auto phase =
                read_key<std::string>(*change, "phase", [&](const Item& i) { return name(i); });
            auto timer = read_timer(*change);
            if (phase && timer) {
                Location phase_location = where(change->get("phase")->item());
                e.overseer.phases.push_back({*phase, std::move(*timer), phase_location});
            }
        }
    }
    if (const Field* f = view->get("end")) {
        auto end = map(f->item(), "'end'", {"after_quiet", "quiet_on"}, end_hints);
        if (end) {
            require(*end, "'end'", {"after_quiet"});
            e.overseer.end = read_timer(*end);
        }
    }
    auto late = [&](const QuietTimer& timer) {
        if (e.steps > 0 && timer.after_quiet >= e.steps) {
            warning(timer.location, "timer-never-fires",
                    "this timer needs {} quiet steps but the run has only {}", timer.after_quiet,
                    e.steps);
        }
    };
    for (const PhaseChange& change : e.overseer.phases) {
        late(change.timer);
    }
    if (e.overseer.end) {
        late(*e.overseer.end);
    }
}

std::optional<QuietTimer> Reader::read_timer(const MapView& map) {
    QuietTimer timer;
    const Field* after = map.get("after_quiet");
    if (!after) {
        return std::nullopt;
    }
    timer.location = where(after->item());
    auto steps = integer_in(after->item(), 1, max_steps);
    bool ok = steps.has_value();
    timer.after_quiet = steps.value_or(0);
    if (const Field* f = map.get("quiet_on")) {
        auto items = list(f->item(), "a list of overseer events");
        ok = ok && items.has_value();
        for (const Item& item : items.value_or(std::vector<Item>{})) {
            auto event = read_event(item);
            ok = ok && event.has_value();
            if (event) {
                timer.quiet_on.push_back(std::move(*event));
            }
        }
    }
    return ok ? std::optional(timer) : std::nullopt;
}

struct EventName {
    std::string_view name;
    OverseerEvent event;
};
constexpr EventName event_names[] = {
    {"gradient_changed", OverseerEvent::GradientChanged},
    {"source_moved", OverseerEvent::SourceMoved},
    {"link_formed", OverseerEvent::LinkFormed},
    {"link_broken", OverseerEvent::LinkBroken},
    {"message", OverseerEvent::Message},
};
constexpr KeyHint event_hints[] = {
    {"recruitment", "it depends on the genome: write 'link_formed' (a link forms) or "
                    "'{ message: recruit }' (a recruitment message is sent)"},
};

std::vector<std::string_view> event_keys() {
    std::vector<std::string_view> keys;
    for (const EventName& e : event_names) {
        keys.push_back(e.name);
    }
    return keys;
}

std::optional<OverseerEvent> Reader::event_kind(const Item& item) {
    auto text = scalar_text(item, "an overseer event");
    if (!text) {
        return std::nullopt;
    }
    for (const EventName& e : event_names) {
        if (*text == e.name) {
            return e.event;
        }
    }
    std::vector<std::string_view> keys = event_keys();
    std::string advice = *text == "recruitment"
                             ? std::string(": ") + std::string(event_hints[0].message)
                             : did_you_mean_or_expected(*text, keys);
    error(where(item), "unknown-value", "unknown overseer event '{}'{}", *text, advice);
    return std::nullopt;
}

// A name or a list of names.
bool Reader::read_names(const Item& item, std::vector<std::string>& names,
                        std::vector<Location>& locations) {
    std::vector<Item> items;
    if (item.node.IsSequence()) {
        items = *list(item, "a list of names");
    } else {
        items.push_back(item);
    }
    bool ok = true;
    for (const Item& one : items) {
        auto text = name(one);
        ok = ok && text.has_value();
        if (text) {
            names.push_back(*text);
            locations.push_back(where(one));
        }
    }
    return ok;
}

// `gradient_changed`, or `{ gradient_changed: [N, S], role: body_bot }`.
std::optional<QuietEvent> Reader::read_event(const Item& item) {
    QuietEvent event;
    event.location = where(item);
    if (!item.node.IsMap()) {
        auto kind = event_kind(item);
        if (!kind) {
            return std::nullopt;
        }
        event.event = *kind;
        return event;
    }
    std::vector<std::string_view> keys = event_keys();
    keys.push_back("role");
    auto view = map_of(item, "an overseer event", keys, event_hints);
    if (!view) {
        return std::nullopt;
    }
    const Field* kind = nullptr;
    for (const Field& f : view->fields) {
        if (f.key == "role") {
            continue;
        }
        if (kind) {
            error(f.key_location, "conflicting-keys",
                  "one overseer event per entry; found both '{}' and '{}'", kind->key, f.key);
            return std::nullopt;
        }
        kind = &f;
    }
    if (!kind) {
        if (view->unknown.empty()) {
            error(view->location, "missing-key", "an overseer event needs the event's name ({})",
                  "gradient_changed, source_moved, link_formed, link_broken or message");
        }
        return std::nullopt;
    }
    event.event = *event_kind({YAML::Node(kind->key), kind->key_location, "an event"});
    bool ok = kind->value.IsNull() || read_names(kind->item(), event.names, event.name_locations);
    if (const Field* role = view->get("role")) {
        event.role = name(role->item());
        event.role_location = where(role->item());
        ok = ok && event.role.has_value();
    }
    return ok ? std::optional(event) : std::nullopt;
}

// ---- Seeds

constexpr std::int64_t max_seed = 0xFFFFFFFF; // the simulator's seeds are 32-bit

std::optional<std::vector<std::uint64_t>> Reader::read_seeds(const Item& item) {
    std::vector<std::uint64_t> seeds;
    if (item.node.IsScalar()) {
        auto seed = integer_in(item, 0, max_seed);
        return seed ? std::optional(std::vector<std::uint64_t>{std::uint64_t(*seed)})
                    : std::nullopt;
    }
    if (item.node.IsSequence()) {
        auto items = *list(item, "a list of seeds");
        if (items.empty()) {
            error(where(item), "out-of-range", "{} lists no seeds", item.what);
            return std::nullopt;
        }
        if (items.size() > std::size_t(max_seeds)) {
            error(where(item), "out-of-range", "{} lists {} seeds; at most {} are allowed",
                  item.what, items.size(), max_seeds);
            return std::nullopt;
        }
        std::set<std::uint64_t> seen;
        bool ok = true;
        for (const Item& one : items) {
            auto seed = integer_in(one, 0, max_seed);
            if (seed && !seen.insert(std::uint64_t(*seed)).second) {
                error(where(one), "duplicate-seed", "seed {} is listed twice", *seed);
                seed.reset();
            }
            ok = ok && seed.has_value();
            seeds.push_back(std::uint64_t(seed.value_or(0)));
        }
        return ok ? std::optional(seeds) : std::nullopt;
    }
    if (!item.node.IsMap()) {
        wrong_type(item, "a seed, a list of seeds or { from: N, count: M }");
        return std::nullopt;
    }
    auto view = map(item, item.what, {"from", "count"});
    require(*view, item.what, {"from", "count"});
    auto from = read_key<std::int64_t>(*view, "from",
                                       [&](const Item& i) { return integer_in(i, 0, max_seed); });
    auto count = read_key<std::int64_t>(*view, "count",
                                        [&](const Item& i) { return integer_in(i, 1, max_seeds); });
    if (!from || !count) {
        return std::nullopt;
    }
    if (*from + *count - 1 > max_seed) {
        error(where(view->get("count")->item()), "out-of-range",
              "seeds {} to {} go past the largest seed, {}", *from, *from + *count - 1, max_seed);
        return std::nullopt;
    }
    for (std::int64_t s = 0; s < *count; ++s) {
        seeds.push_back(std::uint64_t(*from + s));
    }
    return seeds;
}

// ---- Expectations

void Reader::read_expectations(const Field& field, Experiment& e) {
    std::vector<Item> blocks;
    if (field.value.IsSequence()) {
        blocks = *list(field.item(), "a list of expectations");
        if (blocks.empty()) {
            error(where(field.item()), "out-of-range", "'expect' lists no expectations");
        }
    } else {
        blocks.push_back(field.item());
    }
    for (const Item& block : blocks) {
        if (auto x = read_expectation(block, e)) {
            e.expectations.push_back(std::move(*x));
        }
    }
}

std::optional<Expectation> Reader::read_expectation(const Item& item, const Experiment& e) {
    auto view = map(item, "an expectation",
                    {"share", "seeds", "structure", "counts", "groups", "shape", "longest_link",
                     "settled_by", "settled_after"});
    if (!view) {
        return std::nullopt;
    }
    Expectation x;
    x.location = view->location;
    x.seeds = e.seeds;
    bool ok = true;
    if (const Field* f = view->get("share")) {
        auto share = number(f->item());
        if (share && (*share <= 0 || *share > 1)) {
            error(where(f->item()), "out-of-range", "'share' must be in (0, 1], found {}", *share);
            share.reset();
        }
        ok = ok && share.has_value();
        x.share = share.value_or(1);
    }
    if (const Field* f = view->get("seeds")) {
        auto seeds = read_seeds(f->item());
        for (std::uint64_t seed : seeds_known_ ? seeds.value_or(std::vector<std::uint64_t>{})
                                               : std::vector<std::uint64_t>{}) {
            if (std::find(e.seeds.begin(), e.seeds.end(), seed) == e.seeds.end()) {
                error(where(f->item()), "unknown-seed",
                      "seed {} is not among the experiment's seeds", seed);
                seeds.reset();
                break;
            }
        }
        ok = ok && seeds.has_value();
        x.seeds = seeds.value_or(e.seeds);
    }
    if (const Field* f = view->get("structure")) {
        x.structure = read_structure(f->item());
        ok = ok && x.structure.has_value();
    }
    if (const Field* f = view->get("counts")) {
        read_counts(f->item(), x.counts);
    }
    if (const Field* f = view->get("groups")) {
        read_groups(f->item(), x);
    }
    if (const Field* f = view->get("shape")) {
        if (auto checks = list(f->item(), "a list of shape checks")) {
            for (const Item& check : *checks) {
                if (auto read = read_shape_check(check, x)) {
                    x.shape.push_back(*read);
                }
            }
        }
    } else if (view->has("groups")) {
        error(where(view->get("groups")->item()), "missing-key",
              "'groups' are for 'shape' checks, and this expectation has none");
    }
    x.longest_link =
        read_key<double>(*view, "longest_link", [&](const Item& i) { return positive(i); });
    x.longest_link_location =
        x.longest_link ? where(view->get("longest_link")->item()) : Location{};
    auto step = [&](const Item& i) { return integer_in(i, 0, max_steps); };
    x.settled_by = read_key<std::int64_t>(*view, "settled_by", step);
    x.settled_after = read_key<std::int64_t>(*view, "settled_after", step);
    x.settled_by_location = x.settled_by ? where(view->get("settled_by")->item()) : Location{};
    x.settled_after_location =
        x.settled_after ? where(view->get("settled_after")->item()) : Location{};
    if (!view->has("structure") && !view->has("counts") && !view->has("longest_link") &&
        !view->has("shape")) {
        error(view->location, "missing-key",
              "an expectation needs 'structure', 'counts', 'shape' or 'longest_link'");
        return std::nullopt;
    }
    if (!ok) {
        return std::nullopt;
    }
    check_expectation(x, e);
    return x;
}

std::optional<StructureExpectation> Reader::read_structure(const Item& item) {
    auto view = map(item, "'structure'", {"root", "chain", "port", "legs", "tree"});
    if (!view) {
        return std::nullopt;
    }
    StructureExpectation s;
    s.location = view->location;
    s.root_location = view->location;
    if (const Field* f = view->get("root")) {
        auto root = name(f->item());
        if (!root) {
            return std::nullopt;
        }
        s.root_role = *root;
        s.root_location = where(f->item());
    }
    const Field* chain = view->get("chain");
    const Field* tree = view->get("tree");
    if (chain && tree) {
        error(tree->key_location, "conflicting-keys",
              "a structure is a 'chain' or a 'tree', not both");
        return std::nullopt;
    }
    if (!chain && !tree) {
        error(view->location, "missing-key", "'structure' needs 'chain' or 'tree'");
        return std::nullopt;
    }
    if (tree) {
        for (const char* key : {"port", "legs"}) {
            if (const Field* f = view->get(key)) {
                error(f->key_location, "conflicting-keys",
                      "'{}' belongs to a 'chain', not "
                      "a 'tree'",
                      key);
                return std::nullopt;
            }
        }
        auto shape = read_tree(*tree);
        if (!shape) {
            return std::nullopt;
        }
        s.shape = std::move(*shape);
        return s;
    }
    auto shape = read_chain(*view);
    if (!shape) {
        return std::nullopt;
    }
    s.shape = std::move(*shape);
    return s;
}

std::optional<ChainShape> Reader::read_chain(const MapView& structure) {
    ChainShape chain;
    auto length = integer_in(structure.get("chain")->item(), 1, max_robots);
    if (!length) {
        return std::nullopt;
    }
    chain.length = *length;
    if (const Field* f = structure.get("port")) {
        chain.port = name(f->item());
        chain.port_location = where(f->item());
        if (!chain.port) {
            return std::nullopt;
        }
    }
    const Field* legs = structure.get("legs");
    if (!legs) {
        return chain;
    }
    if (!chain.port) {
        error(legs->key_location, "missing-key",
              "legs need the chain's 'port', so that chain and legs can be told apart");
        return std::nullopt;
    }
    std::vector<Item> items;
    if (legs->value.IsSequence()) {
        items = *list(legs->item(), "a list of legs");
    } else {
        items.push_back(legs->item());
    }
    bool ok = true;
    for (const Item& item : items) {
        auto leg = read_legs(item, chain.length);
        if (leg && leg->port == *chain.port) {
            error(leg->port_location, "conflicting-keys",
                  "legs over port {} would continue the chain; give them another port", leg->port);
            leg.reset();
        }
        for (const Legs& other : chain.legs) {
            for (std::int64_t p : leg ? leg->at : std::vector<std::int64_t>{}) {
                if (other.port == leg->port &&
                    std::find(other.at.begin(), other.at.end(), p) != other.at.end()) {
                    error(leg->location, "conflicting-keys",
                          "chain position {} already has a leg over port {}", p, leg->port);
                    leg.reset();
                    break;
                }
            }
        }
        ok = ok && leg.has_value();
        if (leg) {
            chain.legs.push_back(std::move(*leg));
        }
    }
    return ok ? std::optional(chain) : std::nullopt;
}

std::optional<Legs> Reader::read_legs(const Item& item, std::int64_t chain_length) {
    auto view = map(item, "'legs'", {"port", "length", "at"});
    if (!view) {
        return std::nullopt;
    }
    require(*view, "'legs'", {"port", "length", "at"});
    Legs legs;
    legs.location = view->location;
    auto port = read_key<std::string>(*view, "port", [&](const Item& i) { return name(i); });
    auto length = read_key<std::int64_t>(
        *view, "length", [&](const Item& i) { return integer_in(i, 1, max_robots); });
    const Field* at = view->get("at");
    if (!port || !length || !at) {
        return std::nullopt;
    }
    legs.port = *port;
    legs.port_location = where(view->get("port")->item());
    legs.length = *length;
    auto positions = list(at->item(), "a list of chain positions");
    if (!positions) {
        return std::nullopt;
    }
    if (positions->empty()) {
        error(where(at->item()), "out-of-range", "'at' lists no chain positions");
        return std::nullopt;
    }
    bool ok = true;
    for (const Item& p : *positions) {
        auto position = integer_in(p, 0, max_robots);
        if (position && *position >= chain_length) {
            error(where(p), "out-of-range",
                  "chain position {} is past the chain's end: positions run from 0 (the root) "
                  "to {}",
                  *position, chain_length - 1);
            position.reset();
        } else if (position &&
                   std::find(legs.at.begin(), legs.at.end(), *position) != legs.at.end()) {
            error(where(p), "duplicate-key", "chain position {} is listed twice", *position);
            position.reset();
        }
        ok = ok && position.has_value();
        legs.at.push_back(position.value_or(0));
    }
    return ok ? std::optional(legs) : std::nullopt;
}

std::optional<TreeShape> Reader::read_tree(const Field& field) {
    auto text = scalar_text(field.item(), "a tree written as \"(root (child grandchild) leaf)\"");
    if (!text) {
        return std::nullopt;
    }
    auto parsed = parse_tree(*text);
    if (const auto* failure = std::get_if<TreeParseError>(&parsed)) {
        error(offset_location(field.value, failure->offset), "bad-tree", "in the tree: {}",
              failure->message);
        return std::nullopt;
    }
    return TreeShape{std::get<TreeNode>(std::move(parsed)), *text};
}

constexpr KeyHint count_hints[] = {
    {"free", "it is ambiguous: write 'unlinked' for agents in no link, or 'role: { free: N }' "
             "for the agents of role free"},
};

void Reader::read_counts(const Item& item, CountExpectations& counts) {
    auto view = map(item, "'counts'", {"linked", "unlinked", "role", "state"}, count_hints);
    if (!view) {
        return;
    }
    auto range = [&](const Item& i) { return count_range(i); };
    counts.linked = read_key<CountRange>(*view, "linked", range);
    counts.unlinked = read_key<CountRange>(*view, "unlinked", range);
    counts.linked_location = counts.linked ? where(view->get("linked")->item()) : Location{};
    counts.unlinked_location = counts.unlinked ? where(view->get("unlinked")->item()) : Location{};
    if (const Field* f = view->get("role")) {
        if (!f->value.IsMap()) {
            wrong_type(f->item(), "a map of role names to counts");
        }
        std::set<std::string> seen;
        for (const auto& entry : f->value.IsMap() ? f->value : YAML::Node()) {
            Item key{entry.first, f->key_location, "a role's name"};
            auto role = name(key);
            if (role && !seen.insert(*role).second) {
                error(where(key), "duplicate-key", "role '{}' is counted twice", *role);
                continue;
            }
            auto n = count_range(
                {entry.second, where(key), fmt::format("role '{}'", role.value_or(""))});
            if (role && n) {
                counts.roles.push_back({*role, *n, where(key)});
            }
        }
    }
    if (const Field* f = view->get("state")) {
        if (!f->value.IsMap()) {
            wrong_type(f->item(), "a map of state names to { value: count }");
        }
        for (const auto& entry : f->value.IsMap() ? f->value : YAML::Node()) {
            Item key{entry.first, f->key_location, "a state's name"};
            auto state = slot_name(key);
            Item values{entry.second, where(key), fmt::format("state '{}'", state.value_or(""))};
            if (!state) {
                continue;
            }
            if (!entry.second.IsMap()) {
                wrong_type(values, "a map of values to counts");
                continue;
            }
            for (const auto& value : entry.second) {
                Item value_key{value.first, where(key), "a state's value"};
                auto text = scalar_text(value_key, "a value (an enum member, true/false or a "
                                                   "number)");
                auto n = count_range({value.second, where(value_key),
                                      fmt::format("'{}: {}'", *state, text.value_or(""))});
                if (text && n) {
                    counts.states.push_back({*state, *text, *n, where(key), where(value_key)});
                }
            }
        }
    }
}

// `groups: { NAME: { role: R, state: { S: V, ... } }, ... }`.
void Reader::read_groups(const Item& item, Expectation& x) {
    if (!item.node.IsMap()) {
        wrong_type(item, "a map of group names to { role, state }");
        return;
    }
    for (const auto& entry : item.node) {
        Item key{entry.first, where(item), "a group's name"};
        auto group_name = name(key);
        if (!group_name) {
            continue;
        }
        auto view = map({entry.second, where(key), fmt::format("group '{}'", *group_name)},
                        "a group", {"role", "state"});
        if (!view) {
            continue;
        }
        AgentGroup group;
        group.name = *group_name;
        group.location = where(key);
        if (const Field* f = view->get("role")) {
            group.role = name(f->item());
            group.role_location = where(f->item());
        }
        if (const Field* f = view->get("state")) {
            if (!f->value.IsMap()) {
                wrong_type(f->item(), "a map of state names to values");
            }
            for (const auto& state : f->value.IsMap() ? f->value : YAML::Node()) {
                Item state_key{state.first, f->key_location, "a state's name"};
                auto state_name = slot_name(state_key);
                Item value{state.second, where(state_key), "the state's value"};
                auto text = scalar_text(value, "a value (an enum member, true/false or a number)");
                if (state_name && text) {
                    group.states.push_back(
                        {*state_name, *text, {}, where(state_key), where(value)});
                }
            }
        }
        if (!view->has("role") && !view->has("state")) {
            error(group.location, "missing-key",
                  "group '{}' picks every agent; give it a 'role' or a 'state'", group.name);
        }
        bool known = std::any_of(x.groups.begin(), x.groups.end(),
                                 [&](const AgentGroup& g) { return g.name == group.name; });
        if (known) {
            error(group.location, "duplicate-key", "group '{}' is defined twice", group.name);
            continue;
        }
        x.groups.push_back(std::move(group));
    }
}

// A state's name as counts and groups give it: a state, gradient or relay (a name), or a port
// end (`X.in`, `X.out`).
std::optional<std::string> Reader::slot_name(const Item& item) {
    auto text = scalar_text(item, "a state's name");
    if (!text) {
        return std::nullopt;
    }
    std::string_view base = *text;
    for (std::string_view end : {".in", ".out"}) {
        if (base.size() > end.size() && base.ends_with(end)) {
            base.remove_suffix(end.size());
            break;
        }
    }
    if (!looks_like_name(base)) {
        error(where(item), "wrong-type",
              "expected a state's name (letters, digits and '_', not starting with a digit) or a "
              "port end such as X.out, found '{}'",
              *text);
        return std::nullopt;
    }
    return text;
}

// A group named in a shape check: one of the expectation's groups.
std::optional<std::string> Reader::group_name(const Item& item, const Expectation& x) {
    auto text = name(item);
    if (!text) {
        return std::nullopt;
    }
    std::vector<std::string> names;
    for (const AgentGroup& g : x.groups) {
        names.push_back(g.name);
    }
    if (std::find(names.begin(), names.end(), *text) == names.end()) {
        error(where(item), "unknown-group", "no group '{}' in this expectation's 'groups'{}", *text,
              did_you_mean_or_list(*text, names, "it has", "it has none"));
        return std::nullopt;
    }
    return text;
}

// One entry of `shape`: `group` and exactly one measure, whose value carries its parameters.
std::optional<ShapeCheck> Reader::read_shape_check(const Item& item, const Expectation& x) {
    constexpr std::string_view measures[] = {"size",       "connected", "elongation",
                                             "protrusion", "touches",   "angle"};
    auto view = map(item, "a shape check",
                    {"group", "size", "connected", "elongation", "protrusion", "touches", "angle"});
    if (!view) {
        return std::nullopt;
    }
    std::vector<std::string_view> given;
    for (std::string_view m : measures) {
        if (view->has(m)) {
            given.push_back(m);
        }
    }
    if (given.size() != 1) {
        error(view->location, given.empty() ? "missing-key" : "conflicting-keys",
              "a shape check measures one thing: give exactly one of size, connected, elongation, "
              "protrusion, touches, angle{}",
              given.empty() ? std::string() : fmt::format(" (found {})", fmt::join(given, ", ")));
        return std::nullopt;
    }
    const Field* group = view->get("group");
    if (!group) {
        error(view->location, "missing-key", "a shape check needs 'group'");
        return std::nullopt;
    }
    ShapeCheck c;
    c.location = view->location;
    auto first = group_name(group->item(), x);
    bool ok = first.has_value();
    c.group = first.value_or("");
    const std::string_view measure = given.front();
    const Field& f = *view->get(measure);
    auto bounds = [&](const MapView& m) {
        c.at_least =
            read_key<double>(m, "at_least", [&](const Item& i) { return non_negative(i); });
        c.at_most = read_key<double>(m, "at_most", [&](const Item& i) { return non_negative(i); });
        if (!m.has("at_least") && !m.has("at_most")) {
            error(m.location, "missing-key", "'{}' needs 'at_least' or 'at_most'", measure);
            ok = false;
        }
    };
    auto other = [&](const MapView& m, std::string_view key) {
        const Field* named = m.get(key);
        auto text = named ? group_name(named->item(), x) : std::nullopt;
        ok = ok && text.has_value();
        return text.value_or("");
    };
    if (measure == "size") {
        c.measure = ShapeCheck::Measure::Size;
        auto n = count_range(f.item());
        ok = ok && n.has_value();
        c.count = n.value_or(CountRange{});
    } else if (measure == "connected") {
        c.measure = ShapeCheck::Measure::Connected;
        auto yes = boolean(f.item());
        if (yes && !*yes) {
            error(where(f.item()), "unsupported", "'connected' can only be required (true)");
        }
        ok = ok && yes.value_or(false);
    } else if (measure == "touches") {
        c.measure = ShapeCheck::Measure::Touches;
        auto text = group_name(f.item(), x);
        ok = ok && text.has_value();
        c.other = text.value_or("");
    } else if (measure == "elongation") {
        c.measure = ShapeCheck::Measure::Elongation;
        auto m = map(f.item(), "'elongation'", {"at_least", "at_most"});
        ok = ok && m.has_value();
        if (m) {
            bounds(*m);
        }
    } else if (measure == "protrusion") {
        c.measure = ShapeCheck::Measure::Protrusion;
        auto m = map(f.item(), "'protrusion'", {"from", "at_least", "at_most"});
        ok = ok && m.has_value();
        if (m) {
            require(*m, "'protrusion'", {"from"});
            c.other = other(*m, "from");
            bounds(*m);
        }
    } else { // angle
        c.measure = ShapeCheck::Measure::Angle;
        auto m = map(f.item(), "'angle'", {"to", "seen_from", "degrees", "tolerance"});
        ok = ok && m.has_value();
        if (m) {
            require(*m, "'angle'", {"to", "seen_from", "degrees", "tolerance"});
            c.other = other(*m, "to");
            c.from = other(*m, "seen_from");
            auto degrees =
                read_key<double>(*m, "degrees", [&](const Item& i) { return non_negative(i); });
            auto tolerance =
                read_key<double>(*m, "tolerance", [&](const Item& i) { return non_negative(i); });
            for (auto [value, key] : {std::pair{degrees, "degrees"}, {tolerance, "tolerance"}}) {
                if (value && *value > 180) {
                    error(where(m->get(key)->item()), "out-of-range",
                          "'{}' is an angle between two directions, 0 to 180 degrees; found {}",
                          key, *value);
                    ok = false;
                }
            }
            ok = ok && degrees && tolerance;
            c.angle = degrees.value_or(0);
            c.tolerance = tolerance.value_or(0);
        }
    }
    if (!ok) {
        return std::nullopt;
    }
    return c;
}

// `13`, or `[12, 13]`.
std::optional<CountRange> Reader::count_range(const Item& item) {
    if (item.node.IsSequence()) {
        if (item.node.size() != 2) {
            wrong_type(item, "a count or a range [low, high]");
            return std::nullopt;
        }
        auto items = *list(item, "a range");
        auto low = integer_in(items[0], 0, max_robots);
        auto high = integer_in(items[1], 0, max_robots);
        if (low && high && *low > *high) {
            error(where(item), "out-of-range", "the range {} is empty: [{}, {}] has low > high",
                  item.what, *low, *high);
            return std::nullopt;
        }
        return low && high ? std::optional(CountRange{*low, *high}) : std::nullopt;
    }
    if (!item.node.IsScalar()) {
        wrong_type(item, "a count or a range [low, high]");
        return std::nullopt;
    }
    auto n = integer_in(item, 0, max_robots);
    return n ? std::optional(CountRange{*n, *n}) : std::nullopt;
}

// ---- Checks across sections

std::int64_t structure_size(const StructureExpectation& s) {
    if (const auto* tree = std::get_if<TreeShape>(&s.shape)) {
        return static_cast<std::int64_t>(tree_size(tree->root));
    }
    const auto& chain = std::get<ChainShape>(s.shape);
    std::int64_t size = chain.length;
    for (const Legs& legs : chain.legs) {
        size += legs.length * static_cast<std::int64_t>(legs.at.size());
    }
    return size;
}

void Reader::check_expectation(const Expectation& x, const Experiment& e) {
    check_settling(x, e);
    if (!robots_known_) {
        return;
    }
    std::int64_t robots = e.robot_count();
    const CountExpectations& c = x.counts;
    bool reported = false;
    for (const auto& [range, what, location] :
         {std::tuple(c.linked, "linked", c.linked_location),
          std::tuple(c.unlinked, "unlinked", c.unlinked_location)}) {
        if (range && range->min > robots) {
            error(location, "impossible-expectation",
                  "expects at least {} {} agents but the experiment has {} robots", range->min,
                  what, robots);
            reported = true;
        }
    }
    if (!reported && c.linked && c.unlinked &&
        (c.linked->min + c.unlinked->min > robots || c.linked->max + c.unlinked->max < robots)) {
        error(c.unlinked_location, "impossible-expectation",
              "the linked and unlinked counts cannot add up to the {} robots", robots);
    }
    for (const RoleCount& role : c.roles) {
        std::int64_t placed = e.robots_of_role(role.role);
        if (!role.range.contains(placed)) {
            error(role.location, "impossible-expectation",
                  "roles do not change, and the experiment places {} robot{} of role '{}'", placed,
                  placed == 1 ? "" : "s", role.role);
        }
    }
    if (x.structure) {
        check_structure(*x.structure, x, e);
    }
}

void Reader::check_structure(const StructureExpectation& s, const Expectation& x,
                             const Experiment& e) {
    std::int64_t roots = e.robots_of_role(s.root_role);
    if (roots != 1) {
        error(s.root_location, "bad-root",
              "the structure grows from the one robot of role '{}', but the experiment places "
              "{}",
              s.root_role, roots);
    }
    std::int64_t size = structure_size(s);
    std::int64_t robots = e.robot_count();
    if (size > robots) {
        error(s.location, "impossible-expectation",
              "the structure has {} agents but the experiment has {} robots", size, robots);
        return;
    }
    if (x.counts.linked && size > 1 && x.counts.linked->max < size) {
        error(s.location, "impossible-expectation",
              "the structure links {} agents but at most {} are expected to be linked", size,
              x.counts.linked->max);
    }
    if (x.counts.unlinked && size > 1 && x.counts.unlinked->min > robots - size) {
        error(s.location, "impossible-expectation",
              "the structure links {} of {} agents, so at most {} can be unlinked", size, robots,
              robots - size);
    }
}

void Reader::check_settling(const Expectation& x, const Experiment& e) {
    if (e.steps <= 0) {
        return;
    }
    if (x.settled_by && *x.settled_by > e.steps) {
        error(x.settled_by_location, "impossible-expectation",
              "'settled_by' is step {}, after the run's last step ({})", *x.settled_by, e.steps);
    }
    if (x.settled_after && *x.settled_after >= e.steps) {
        error(x.settled_after_location, "impossible-expectation",
              "'settled_after' is step {}, but the run ends at step {}", *x.settled_after, e.steps);
    }
    if (x.settled_by && x.settled_after && *x.settled_after > *x.settled_by) {
        error(x.settled_after_location, "impossible-expectation",
              "'settled_after' ({}) is later than 'settled_by' ({})", *x.settled_after,
              *x.settled_by);
    }
}

struct Box {
    double x0, x1, y0, y1;
};

Box bounds(const Placement& place, std::int64_t count) {
    struct Visitor {
        std::int64_t count;
        Box operator()(const UniformPlacement& p) const {
            return {p.x.min, p.x.max, p.y.min, p.y.max};
        }
        Box operator()(const CentralPlacement& p) const {
            return {p.center.x - p.radius, p.center.x + p.radius, p.center.y - p.radius,
                    p.center.y + p.radius};
        }
        Box operator()(const PeripheryPlacement& p) const {
            return {p.center.x - p.outer, p.center.x + p.outer, p.center.y - p.outer,
                    p.center.y + p.outer};
        }
        Box operator()(const GridPlacement& p) const {
            std::int64_t columns = std::min(p.columns, count);
            std::int64_t rows = (count + p.columns - 1) / p.columns;
            double x1 = p.origin.x + double(columns - 1) * p.spacing;
            double y1 = p.origin.y + double(rows - 1) * p.spacing;
            return {p.origin.x, x1, p.origin.y, y1};
        }
        Box operator()(const FixedPlacement& p) const {
            Box box{p.points[0].x, p.points[0].x, p.points[0].y, p.points[0].y};
            for (Point2 q : p.points) {
                box = {std::min(box.x0, q.x), std::max(box.x1, q.x), std::min(box.y0, q.y),
                       std::max(box.y1, q.y)};
            }
            return box;
        }
    };
    return std::visit(Visitor{count}, place);
}

// Every robot's body must fit in the arena: centres at least a radius inside the walls.
void Reader::check_fits(const RobotGroup& group, const Experiment& e) {
    double r = e.robot.diameter / 2;
    double half_width = e.arena.width / 2 - r;
    double half_height = e.arena.height / 2 - r;
    auto inside = [&](Point2 p) {
        return p.x >= -half_width && p.x <= half_width && p.y >= -half_height && p.y <= half_height;
    };
    std::string room =
        fmt::format("[{}, {}] x [{}, {}]", -half_width, half_width, -half_height, half_height);
    if (half_width < 0 || half_height < 0) {
        error(group.place_location, "placement-outside-arena",
              "a robot of diameter {} does not fit in a {} x {} arena", e.robot.diameter,
              e.arena.width, e.arena.height);
        return;
    }
    if (const auto* fixed = std::get_if<FixedPlacement>(&group.place)) {
        for (std::size_t i = 0; i < fixed->points.size(); ++i) {
            if (!inside(fixed->points[i])) {
                error(fixed->locations[i], "placement-outside-arena",
                      "a robot at {} is outside the arena: centres must lie in {} (a {} x {} "
                      "arena, robots of diameter {})",
                      show(fixed->points[i]), room, e.arena.width, e.arena.height,
                      e.robot.diameter);
            }
        }
        return;
    }
    Box box = bounds(group.place, group.count);
    if (!inside({box.x0, box.y0}) || !inside({box.x1, box.y1})) {
        error(group.place_location, "placement-outside-arena",
              "this placement spans [{}, {}] x [{}, {}], beyond the arena: centres must lie in "
              "{} (a {} x {} arena, robots of diameter {})",
              box.x0, box.x1, box.y0, box.y1, room, e.arena.width, e.arena.height,
              e.robot.diameter);
    }
}

// Random placements must have room for the group's bodies: their total area at most the
// area their centres' region, grown by a radius, offers (a necessary condition).
void Reader::check_density(const RobotGroup& group, const Experiment& e) {
    double r = e.robot.diameter / 2;
    double pi = std::numbers::pi;
    double room = 0;
    if (const auto* p = std::get_if<UniformPlacement>(&group.place)) {
        double w = p->x.max - p->x.min;
        double h = p->y.max - p->y.min;
        room = w * h + 2 * (w + h) * r + pi * r * r;
    } else if (const auto* c = std::get_if<CentralPlacement>(&group.place)) {
        room = pi * (c->radius + r) * (c->radius + r);
    } else if (const auto* ring = std::get_if<PeripheryPlacement>(&group.place)) {
        double inner = std::max(0.0, ring->inner - r);
        room = pi * ((ring->outer + r) * (ring->outer + r) - inner * inner);
    } else {
        return;
    }
    double bodies = double(group.count) * pi * r * r;
    if (group.count > 1 && bodies > room) {
        error(group.place_location, "placement-too-dense",
              "{} robots of diameter {} cannot fit in this area without overlapping", group.count,
              e.robot.diameter);
    }
}

// Robots at given positions (grids and 'at' lists, across groups) must not overlap.
void Reader::check_overlaps(const Experiment& e) {
    std::vector<std::pair<Point2, Location>> fixed;
    for (const RobotGroup& group : e.robots) {
        if (const auto* grid = std::get_if<GridPlacement>(&group.place)) {
            if (group.count > 1 && grid->spacing < e.robot.diameter) {
                error(group.place_location, "robots-overlap",
                      "the grid's spacing {} is less than a robot's diameter ({}): neighbours "
                      "overlap",
                      grid->spacing, e.robot.diameter);
            }
            for (std::int64_t i = 0; i < group.count; ++i) {
                Point2 p{grid->origin.x + double(i % grid->columns) * grid->spacing,
                         grid->origin.y + double(i / grid->columns) * grid->spacing};
                fixed.push_back({p, group.place_location});
            }
        } else if (const auto* at = std::get_if<FixedPlacement>(&group.place)) {
            for (std::size_t i = 0; i < at->points.size(); ++i) {
                fixed.push_back({at->points[i], at->locations[i]});
            }
        }
    }
    if (fixed.size() > max_overlap_checks) {
        return;
    }
    double limit = e.robot.diameter * (1 - 1e-9);
    for (std::size_t i = 1; i < fixed.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            double distance = std::hypot(fixed[i].first.x - fixed[j].first.x,
                                         fixed[i].first.y - fixed[j].first.y);
            if (distance < limit && fixed[i].second != fixed[j].second) {
                error(fixed[i].second, "robots-overlap",
                      "a robot at {} overlaps the one at {}: their centres are {:.3g} apart, less "
                      "than a diameter ({})",
                      show(fixed[i].first), show(fixed[j].first), distance, e.robot.diameter);
                break;
            }
        }
    }
}

void Reader::check_placements(const Experiment& e) {
    for (const RobotGroup& group : e.robots) {
        check_fits(group, e);
        check_density(group, e);
    }
    check_overlaps(e);
}

} // namespace

std::size_t Expectation::required_passes() const {
    double needed = std::ceil(share * double(seeds.size()) - 1e-9);
    return static_cast<std::size_t>(std::max(needed, 0.0));
}

std::optional<Experiment> load_experiment(const SourceFile& source, Diagnostics& diagnostics) {
    Reader reader(source, diagnostics);
    std::optional<Experiment> experiment;
    try {
        if (auto root = reader.parse()) {
            experiment = reader.experiment(*root);
        }
    } catch (const std::exception& e) {
        // yaml-cpp's accessors throw on inconsistent nodes; report, never crash.
        reader.flush();
        diagnostics.error({}, "internal-error", "could not read the experiment: {}", e.what());
        return std::nullopt;
    }
    reader.flush();
    if (diagnostics.has_errors()) {
        return std::nullopt;
    }
    return experiment;
}

ExperimentLoad load_experiment_file(const std::string& path) {
    ExperimentLoad load;
    std::string reason;
    if (std::filesystem::path(path).extension() == ".genome") {
        // Read as YAML, a genome's errors would not tell what went wrong.
        reason = "this is a genome; devo sim and devo test take an experiment (.experiment) "
                 "that names its genome (docs/experiments.md), and devo check checks a genome";
    } else {
        load.source = read_source(path, reason, "an experiment");
    }
    if (!load.source) {
        load.source = std::make_unique<SourceFile>(path, "");
        load.diagnostics = std::make_unique<Diagnostics>(*load.source);
        load.diagnostics->error({}, "unreadable-file", "{}", reason);
        return load;
    }
    load.diagnostics = std::make_unique<Diagnostics>(*load.source);
    load.experiment = load_experiment(*load.source, *load.diagnostics);
    return load;
}

TreeNode chain_tree(const ChainShape& chain) {
    std::string port = chain.port.value_or("n");
    TreeNode next;
    for (std::int64_t position = chain.length - 1; position >= 0; --position) {
        TreeNode node{fmt::format("{}{}", port, position), {}};
        if (position < chain.length - 1) {
            node.children.push_back(std::move(next));
        }
        for (const Legs& legs : chain.legs) {
            if (std::find(legs.at.begin(), legs.at.end(), position) != legs.at.end()) {
                node.children.push_back(path_of(legs.port, legs.length));
            }
        }
        next = std::move(node);
    }
    return next;
}

} // namespace devo::experiment
