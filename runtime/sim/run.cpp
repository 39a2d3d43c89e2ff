// Running experiments: binding to the genome, placement, the overseer, expectations, outputs.
#include "runtime/sim/run.h"
#include "runtime/sim/portable_random.h"

#include "compiler/bytecode.h"
#include "compiler/front_end.h"
#include "compiler/lower.h"
#include "compiler/suggest.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <unordered_map>
#include <variant>

namespace devo::sim {

namespace {

// A --set value: true, false, a decimal integer (an int), or a decimal number with a fraction
// or an exponent (a real); no hex, no infinity or NaN, nothing after it.
std::optional<std::variant<std::int64_t, double, bool>> set_value(const std::string& text) {
    if (text == "true" || text == "false") {
        return text == "true";
    }
    const char* first = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
    const char* last = text.data() + text.size();
    const bool signed_twice = first != text.data() && *first == '-'; // "+-3"
    if (first == last || signed_twice ||
        !(std::isdigit(static_cast<unsigned char>(*first)) || *first == '-' || *first == '.')) {
        return std::nullopt;
    }
    if (text.find_first_of(".eE") == std::string::npos) {
        std::int64_t n = 0;
        auto [end, error] = std::from_chars(first, last, n);
        if (error != std::errc() || end != last) {
            return std::nullopt;
        }
        return n;
    }
    double d = 0;
    auto [end, error] = std::from_chars(first, last, d, std::chars_format::general);
    if (error != std::errc() || end != last || !std::isfinite(d)) {
        return std::nullopt;
    }
    return d;
}

int find_index(const std::vector<std::string>& names, const std::string& name) {
    auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// A parameter value as the genome holds it (reals in thousandths), or an error text.
std::optional<std::int32_t> param_value(const ir::Param& p,
                                        const std::variant<std::int64_t, double, bool>& v,
                                        std::string& error) {
    double number = 0;
    if (p.kind == ir::ParamKind::Bool) {
        if (!std::holds_alternative<bool>(v)) {
            error = fmt::format("parameter '{}' is a bool: write true or false", p.name);
            return std::nullopt;
        }
        return std::get<bool>(v) ? 1 : 0;
    }
    if (std::holds_alternative<bool>(v)) {
        error = fmt::format("parameter '{}' is a number, not a bool", p.name);
        return std::nullopt;
    }
    number = std::holds_alternative<double>(v) ? std::get<double>(v)
                                               : static_cast<double>(std::get<std::int64_t>(v));
    if (p.kind == ir::ParamKind::Int || p.kind == ir::ParamKind::Enum) {
        if (std::holds_alternative<double>(v) && number != std::floor(number)) {
            error = fmt::format("parameter '{}' is an integer, not {}", p.name, number);
            return std::nullopt;
        }
    } else {
        number *= 1000.0; // reals are thousandths
    }
    double rounded = std::round(number);
    if (rounded < p.low || rounded > p.high) {
        bool real = p.kind == ir::ParamKind::Real;
        error = real ? fmt::format("{} is outside the range {:.3f}..{:.3f} of '{}'",
                                   rounded / 1000.0, p.low / 1000.0, p.high / 1000.0, p.name)
                     : fmt::format("{} is outside the range {}..{} of '{}'", rounded, p.low, p.high,
                                   p.name);
        return std::nullopt;
    }
    return static_cast<std::int32_t>(rounded);
}

std::string did_you_mean(const std::string& wrong, const std::vector<std::string>& names);
std::string did_you_mean_or_list(const std::string& wrong, const std::vector<std::string>& names,
                                 const char* listing, const char* none);

// The value a state count asks for: an enum member by name, true/false or a whole number.
std::optional<std::int32_t> state_value(const ir::Slot& slot, const std::string& text,
                                        std::string& why) {
    if (!slot.members.empty()) {
        int member = find_index(slot.members, text);
        if (member < 0) {
            why = fmt::format("'{}' is not a member of state '{}' ({}){}", text, slot.name,
                              fmt::join(slot.members, ", "), did_you_mean(text, slot.members));
            return std::nullopt;
        }
        return member;
    }
    if (text == "true" || text == "false") {
        return text == "true" ? 1 : 0;
    }
    std::int32_t value = 0;
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) {
        why = fmt::format("state '{}' holds numbers; '{}' is not one", slot.name, text);
        return std::nullopt;
    }
    return value;
}

std::string did_you_mean(const std::string& wrong, const std::vector<std::string>& names) {
    std::vector<std::string_view> candidates(names.begin(), names.end());
    std::string best = closest_name(wrong, candidates);
    return best.empty() ? "" : fmt::format("; did you mean '{}'?", best);
}

// did_you_mean, or else "; LISTING a, b, c" of every name ("; NONE" when there are none).
std::string did_you_mean_or_list(const std::string& wrong, const std::vector<std::string>& names,
                                 const char* listing, const char* none) {
    std::string close = did_you_mean(wrong, names);
    return !close.empty()  ? close
           : names.empty() ? fmt::format("; {}", none)
                           : fmt::format("; {} {}", listing, fmt::join(names, ", "));
}

// The overseer's events name gradients, messages, ports and roles of the genome.
OverseerTimer resolve_timer(const ir::Module& module, const QuietTimer& timer,
                            Diagnostics& diagnostics) {
    OverseerTimer out;
    out.after_quiet = timer.after_quiet;
    std::vector<std::string> gradients, messages, ports;
    for (const auto& g : module.gradients) {
        gradients.push_back(g.name);
    }
    for (const auto& m : module.messages) {
        messages.push_back(m.name);
    }
    for (const auto& p : module.ports) {
        ports.push_back(p.name);
    }
    for (const QuietEvent& e : timer.quiet_on) {
        EventWatch watch{e.event, {}, -1};
        const bool about_gradients =
            e.event == OverseerEvent::GradientChanged || e.event == OverseerEvent::SourceMoved;
        const std::vector<std::string>& names = about_gradients                     ? gradients
                                                : e.event == OverseerEvent::Message ? messages
                                                                                    : ports;
        const char* kind = about_gradients                     ? "gradient"
                           : e.event == OverseerEvent::Message ? "message"
                                                               : "port";
        for (std::size_t i = 0; i < e.names.size(); ++i) {
            int index = find_index(names, e.names[i]);
            if (index < 0) {
                Location at = i < e.name_locations.size() ? e.name_locations[i] : e.location;
                diagnostics.error(at, "unknown-name", "genome '{}' has no {} '{}'{}", module.name,
                                  kind, e.names[i], did_you_mean(e.names[i], names));
            }
            watch.indices.push_back(index);
        }
        if (e.role) {
            watch.role = find_index(module.roles, *e.role);
            if (watch.role < 0) {
                diagnostics.error(e.role_location, "unknown-role", "genome '{}' has no role '{}'{}",
                                  module.name, *e.role, did_you_mean(*e.role, module.roles));
            }
        }
        out.watches.push_back(std::move(watch));
    }
    return out;
}

} // namespace

bool use_engine(PreparedExperiment& prepared, Engine engine, std::string& error) {
    if (engine == Engine::Vm) {
        prepared.code = prepared.vm.get();
        return true;
    }
    if (!prepared.cpp) {
        prepared.cpp = CppEngine::load(*prepared.program, {}, error);
        if (!prepared.cpp) {
            return false;
        }
    }
    prepared.code = &prepared.cpp->code();
    return true;
}

std::optional<PreparedExperiment> prepare_experiment(const Experiment& experiment,
                                                     const std::vector<std::string>& overrides,
                                                     Diagnostics& diagnostics,
                                                     std::string& genome_report) {
    PreparedExperiment out;
    out.experiment = experiment;
    FrontEndResult genome = check_file(experiment.genome_path);
    if (!genome.ok()) {
        genome_report = render(*genome.diagnostics);
        diagnostics.error(experiment.genome_location, "genome-errors",
                          "genome '{}' does not check clean", experiment.genome);
        return std::nullopt;
    }
    out.module = lower_genome(*genome.genome, genome.checked, genome.source->text());
    out.image = encode_image(out.module);
    out.program = std::make_unique<core::Program>();
    core::VerifyError error = core::load_program(
        out.image.data(), static_cast<std::uint32_t>(out.image.size()), *out.program);
    if (!error.ok()) {
        diagnostics.error(experiment.genome_location, "internal",
                          "the genome's image was refused: {}", error.reason);
        return std::nullopt;
    }
    out.vm = std::make_unique<core::Interpreter>(*out.program);
    out.code = out.vm.get();
    for (const auto& p : out.module.params) {
        out.params.push_back(p.value);
    }
    std::vector<std::string> param_names;
    for (const auto& p : out.module.params) {
        param_names.push_back(p.name);
    }
    for (const ParamValue& pv : experiment.params) {
        int index = find_index(param_names, pv.name);
        if (index < 0) {
            diagnostics.error(pv.name_location, "unknown-param",
                              "genome '{}' has no parameter '{}'", out.module.name, pv.name);
            continue;
        }
        std::string why;
        if (auto value =
                param_value(out.module.params[static_cast<std::size_t>(index)], pv.value, why)) {
            out.params[static_cast<std::size_t>(index)] = *value;
        } else {
            diagnostics.error(pv.value_location, "param-value", "{}", why);
        }
    }
    for (const std::string& o : overrides) {
        auto eq = o.find('=');
        std::string name = o.substr(0, eq);
        int index = eq == std::string::npos ? -1 : find_index(param_names, name);
        if (eq == std::string::npos) {
            diagnostics.error({}, "bad-set", "--set {}: expected NAME=VALUE", o);
            continue;
        }
        if (index < 0) {
            diagnostics.error({}, "bad-set", "--set {}: genome '{}' has no parameter '{}'{}", o,
                              out.module.name, name,
                              did_you_mean_or_list(name, param_names, "it has", "it has none"));
            continue;
        }
        std::string text = o.substr(eq + 1);
        std::optional<std::variant<std::int64_t, double, bool>> v = set_value(text);
        if (!v) {
            diagnostics.error({}, "bad-set",
                              "--set {}: '{}' is not a decimal number, true or false", o, text);
            continue;
        }
        std::string why;
        if (auto value = param_value(out.module.params[static_cast<std::size_t>(index)], *v, why)) {
            out.params[static_cast<std::size_t>(index)] = *value;
        } else {
            diagnostics.error({}, "bad-set", "--set {}: {}", o, why);
        }
    }
    for (const RobotGroup& group : experiment.robots) {
        int role = find_index(out.module.roles, group.role);
        if (role < 0) {
            diagnostics.error(group.role_location, "unknown-role", "genome '{}' has no role '{}'",
                              out.module.name, group.role);
        }
        out.group_roles.push_back(static_cast<std::uint8_t>(std::max(role, 0)));
    }
    const RobotModel* model = find_robot_model(experiment.robot.preset);
    if (!model) {
        diagnostics.error(experiment.robot.location, "unknown-robot", "unknown robot '{}'",
                          experiment.robot.preset);
        return std::nullopt;
    }
    out.world.robot = *model;
    out.world.robot.radius = experiment.robot.diameter / 2;
    out.world.arena_width = experiment.arena.width;
    out.world.arena_height = experiment.arena.height;
    out.world.neighbourhood = experiment.neighbourhood.model == NeighbourhoodKind::TrimmedDelaunay
                                  ? NeighbourhoodModel::TrimmedDelaunay
                                  : NeighbourhoodModel::UnitDisk;
    out.world.cutoff = experiment.neighbourhood.cutoff > 0 ? experiment.neighbourhood.cutoff
                                                           : 3.56 * experiment.robot.diameter;
    out.world.refresh_period = static_cast<int>(experiment.neighbourhood.refresh);
    out.world.linked_always = experiment.neighbourhood.linked_always;
    out.world.params = out.params;
    for (const PhaseChange& change : experiment.overseer.phases) {
        int phase = find_index(out.module.phases, change.phase);
        if (phase < 0) {
            diagnostics.error(change.phase_location, "unknown-phase",
                              "genome '{}' has no phase '{}'{}", out.module.name, change.phase,
                              did_you_mean(change.phase, out.module.phases));
        }
        OverseerTimer timer = resolve_timer(out.module, change.timer, diagnostics);
        timer.phase = phase;
        out.phase_timers.push_back(std::move(timer));
    }
    if (experiment.overseer.end) {
        out.end_timer = resolve_timer(out.module, *experiment.overseer.end, diagnostics);
    }
    for (const Expectation& e : experiment.expectations) {
        if (e.structure) {
            if (find_index(out.module.roles, e.structure->root_role) < 0) {
                diagnostics.error(e.structure->root_location, "unknown-role",
                                  "genome '{}' has no role '{}'", out.module.name,
                                  e.structure->root_role);
            }
            if (const auto* chain = std::get_if<ChainShape>(&e.structure->shape)) {
                std::vector<std::string> ports;
                for (const auto& p : out.module.ports) {
                    ports.push_back(p.name);
                }
                if (chain->port && find_index(ports, *chain->port) < 0) {
                    diagnostics.error(chain->port_location, "unknown-port",
                                      "genome '{}' has no port '{}'", out.module.name,
                                      *chain->port);
                }
                for (const Legs& legs : chain->legs) {
                    if (find_index(ports, legs.port) < 0) {
                        diagnostics.error(legs.port_location, "unknown-port",
                                          "genome '{}' has no port '{}'", out.module.name,
                                          legs.port);
                    }
                }
            }
        }
        for (const RoleCount& rc : e.counts.roles) {
            if (find_index(out.module.roles, rc.role) < 0) {
                diagnostics.error(rc.location, "unknown-role", "genome '{}' has no role '{}'",
                                  out.module.name, rc.role);
            }
        }
        for (const StateCount& sc : e.counts.states) {
            const ir::Slot* slot = nullptr;
            std::vector<std::string> names;
            for (const auto& candidate : out.module.slots) {
                names.push_back(candidate.name);
                slot = candidate.name == sc.state ? &candidate : slot;
            }
            if (slot == nullptr) {
                diagnostics.error(sc.state_location, "unknown-state",
                                  "genome '{}' has no state '{}'{}", out.module.name, sc.state,
                                  did_you_mean(sc.state, names));
                continue;
            }
            std::string why;
            if (!state_value(*slot, sc.value, why)) {
                diagnostics.error(sc.value_location, "state-value", "{}", why);
            }
        }
    }
    if (diagnostics.has_errors()) {
        return std::nullopt;
    }
    return out;
}

namespace {

// Robots placed so far, by cell of a diameter's side: whether a new body would overlap one.
class PlacedBodies {
  public:
    explicit PlacedBodies(double diameter) : diameter_(diameter) {}

    bool overlaps(double x, double y) const {
        const std::int64_t cx = cell(x), cy = cell(y);
        for (std::int64_t i = cx - 1; i <= cx + 1; ++i) {
            for (std::int64_t j = cy - 1; j <= cy + 1; ++j) {
                auto it = cells_.find(key(i, j));
                if (it == cells_.end()) {
                    continue;
                }
                for (auto [px, py] : it->second) {
                    if ((px - x) * (px - x) + (py - y) * (py - y) < diameter_ * diameter_) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    void add(double x, double y) { cells_[key(cell(x), cell(y))].emplace_back(x, y); }

  private:
    std::int64_t cell(double v) const {
        return static_cast<std::int64_t>(std::floor(v / diameter_));
    }
    static std::int64_t key(std::int64_t i, std::int64_t j) { return i * 0x100000000ll + j; }
    double diameter_;
    std::unordered_map<std::int64_t, std::vector<std::pair<double, double>>> cells_;
};

// The draws a random placement may take for one robot before the run gives up on the region.
constexpr int placement_draws = 1000;

// Positions of every robot of the experiment, group by group, from the run's seed. Given
// positions (grids, `at` lists) are taken as they are (the loader checked that they do not
// overlap); a random placement draws again while the body would overlap a robot already
// placed, given or drawn. Every draw is unit_interval's, the same with any standard library.
std::vector<AgentSetup> place_robots(const PreparedExperiment& p, std::uint64_t seed) {
    std::mt19937_64 random(seed * 0x9E3779B97F4A7C15ull + 1);
    const double half_w = p.world.arena_width / 2 - p.world.robot.radius;
    const double half_h = p.world.arena_height / 2 - p.world.robot.radius;
    PlacedBodies placed(2 * p.world.robot.radius);
    auto given = [](const RobotGroup& group) {
        return std::holds_alternative<GridPlacement>(group.place) ||
               std::holds_alternative<FixedPlacement>(group.place);
    };
    // A robot's position: given, or drawn from its group's region.
    auto position = [&](const RobotGroup& group, std::int64_t i) {
        double x = 0, y = 0;
        std::visit(
            [&](const auto& place) {
                using T = std::decay_t<decltype(place)>;
                if constexpr (std::is_same_v<T, UniformPlacement>) {
                    x = place.x.min + unit_interval(random) * (place.x.max - place.x.min);
                    y = place.y.min + unit_interval(random) * (place.y.max - place.y.min);
                } else if constexpr (std::is_same_v<T, CentralPlacement>) {
                    double r = place.radius * std::sqrt(unit_interval(random));
                    double a = unit_interval(random) * 6.283185307179586;
                    x = place.center.x + r * std::cos(a);
                    y = place.center.y + r * std::sin(a);
                } else if constexpr (std::is_same_v<T, PeripheryPlacement>) {
                    double inner2 = place.inner * place.inner, outer2 = place.outer * place.outer;
                    double r = std::sqrt(inner2 + unit_interval(random) * (outer2 - inner2));
                    double a = unit_interval(random) * 6.283185307179586;
                    x = place.center.x + r * std::cos(a);
                    y = place.center.y + r * std::sin(a);
                } else if constexpr (std::is_same_v<T, GridPlacement>) {
                    x = place.origin.x + place.spacing * static_cast<double>(i % place.columns);
                    y = place.origin.y + place.spacing * static_cast<double>(i / place.columns);
                } else {
                    x = place.points[static_cast<std::size_t>(i)].x;
                    y = place.points[static_cast<std::size_t>(i)].y;
                }
            },
            group.place);
        return std::pair{std::clamp(x, -half_w, half_w), std::clamp(y, -half_h, half_h)};
    };
    for (const RobotGroup& group : p.experiment.robots) {
        if (given(group)) {
            for (std::int64_t i = 0; i < group.count; ++i) {
                auto [x, y] = position(group, i);
                placed.add(x, y);
            }
        }
    }
    std::vector<AgentSetup> out;
    for (std::size_t g = 0; g < p.experiment.robots.size(); ++g) {
        const RobotGroup& group = p.experiment.robots[g];
        for (std::int64_t i = 0; i < group.count; ++i) {
            auto [x, y] = position(group, i);
            if (!given(group)) {
                for (int draw = 1; placed.overlaps(x, y); ++draw) {
                    if (draw == placement_draws) {
                        throw PlacementError(fmt::format(
                            "{}: seed {}: robot {} of the {} group at line {} overlaps a robot "
                            "already placed in each of {} draws; its region is too crowded",
                            p.experiment.name, seed, i + 1,
                            p.module.roles.empty() ? std::string("agent")
                                                   : p.module.roles[p.group_roles[g]],
                            group.location.line, placement_draws));
                    }
                    std::tie(x, y) = position(group, i);
                }
                placed.add(x, y);
            }
            double heading = (unit_interval(random) - 0.5) * 6.283185307179586;
            out.push_back({p.group_roles[g], x, y, heading});
        }
    }
    return out;
}

int port_index(const PreparedExperiment& p, const std::string& name) {
    for (std::size_t i = 0; i < p.module.ports.size(); ++i) {
        if (p.module.ports[i].name == name) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

// The agents linked below `agent` through P.out links on `port` (-1: any port).
std::vector<int> children(const World& world, int agent, int port) {
    std::vector<int> out;
    const core::Agent& a = world.agent(agent);
    for (int l = 0; l < a.link_count(); ++l) {
        if (a.link(l).end == 1 && (port < 0 || a.link(l).port == port)) {
            out.push_back(a.link(l).peer);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

int component_size(const World& world, int root) {
    std::set<int> seen{root};
    std::vector<int> todo{root};
    while (!todo.empty()) {
        int a = todo.back();
        todo.pop_back();
        const core::Agent& agent = world.agent(a);
        for (int l = 0; l < agent.link_count(); ++l) {
            if (seen.insert(agent.link(l).peer).second) {
                todo.push_back(agent.link(l).peer);
            }
        }
    }
    return static_cast<int>(seen.size());
}

std::string tree_of(const World& world, int agent, int depth = 0) {
    std::vector<std::string> parts;
    if (depth < 64) {
        for (int c : children(world, agent, -1)) {
            parts.push_back(tree_of(world, c, depth + 1));
        }
    }
    std::sort(parts.begin(), parts.end());
    std::string out = "(";
    for (const auto& part : parts) {
        out += part;
    }
    return out + ")";
}

CheckResult check_structure(const PreparedExperiment& p, const World& world,
                            const StructureExpectation& s, const std::vector<std::uint8_t>& roles) {
    int root_role = find_index(p.module.roles, s.root_role);
    int root = -1;
    for (int a = 0; a < world.size(); ++a) {
        if (roles[static_cast<std::size_t>(a)] == root_role) {
            root = a;
            break;
        }
    }
    if (root < 0) {
        return {"structure", false, fmt::format("no robot has role {}", s.root_role)};
    }
    if (const auto* tree = std::get_if<TreeShape>(&s.shape)) {
        std::string found = tree_of(world, root);
        bool ok = found == canonical_tree(tree->root) &&
                  component_size(world, root) ==
                      static_cast<int>(std::count(found.begin(), found.end(), '('));
        return {fmt::format("structure: tree {}", tree->text), ok, fmt::format("grew {}", found)};
    }
    const auto& chain = std::get<ChainShape>(s.shape);
    int port = chain.port ? port_index(p, *chain.port) : -1;
    std::vector<int> body{root};
    while (body.size() < 200) {
        std::vector<int> next = children(world, body.back(), port);
        if (next.size() != 1) {
            if (next.size() > 1) {
                return {fmt::format("structure: chain of {}", chain.length), false,
                        fmt::format("agent {} at position {} has {} children", body.back(),
                                    body.size() - 1, next.size())};
            }
            break;
        }
        body.push_back(next[0]);
    }
    std::string what = fmt::format("structure: chain of {}{}", chain.length,
                                   chain.port ? " over " + *chain.port : "");
    std::int64_t expected_size = chain.length;
    std::string detail = fmt::format("chain of {}", body.size());
    bool ok = static_cast<std::int64_t>(body.size()) == chain.length;
    for (const Legs& legs : chain.legs) {
        what += fmt::format(", legs of {} over {} at", legs.length, legs.port);
        int leg_port = port_index(p, legs.port);
        std::set<std::int64_t> at(legs.at.begin(), legs.at.end());
        for (std::int64_t position : legs.at) {
            what += fmt::format(" {}", position);
        }
        detail += ", legs";
        for (std::size_t position = 0; position < body.size(); ++position) {
            int length = 0;
            int cursor = body[position];
            for (;;) {
                std::vector<int> next = children(world, cursor, leg_port);
                if (next.empty() || length > 64) {
                    break;
                }
                cursor = next[0];
                ++length;
            }
            bool wanted = at.count(static_cast<std::int64_t>(position)) != 0;
            ok = ok && length == (wanted ? legs.length : 0);
            if (length > 0) {
                detail += fmt::format(" {}@{}", length, position);
            }
        }
        expected_size += legs.length * static_cast<std::int64_t>(legs.at.size());
    }
    int size = component_size(world, root);
    ok = ok && size == expected_size;
    detail += fmt::format(", {} agents linked to the root", size);
    return {what, ok, detail};
}

std::vector<CheckResult> check(const PreparedExperiment& p, const World& world,
                               const Expectation& e, const std::vector<std::uint8_t>& roles) {
    std::vector<CheckResult> out;
    if (e.structure) {
        out.push_back(check_structure(p, world, *e.structure, roles));
    }
    int linked = 0;
    for (int a = 0; a < world.size(); ++a) {
        linked += world.agent(a).link_count() > 0 ? 1 : 0;
    }
    if (e.longest_link) {
        // Each link once, from its P.out end.
        double longest = 0;
        int from = -1, to = -1;
        for (int a = 0; a < world.size(); ++a) {
            const core::Agent& agent = world.agent(a);
            for (int l = 0; l < agent.link_count(); ++l) {
                const int b = agent.link(l).peer;
                if (agent.link(l).end == 1 && b < world.size()) {
                    const double length =
                        std::hypot(world.x(b) - world.x(a), world.y(b) - world.y(a));
                    if (length > longest) {
                        longest = length;
                        from = a;
                        to = b;
                    }
                }
            }
        }
        out.push_back({fmt::format("longest link {}", *e.longest_link), longest <= *e.longest_link,
                       from < 0 ? std::string("no links")
                                : fmt::format("{:.3f} ({} -> {})", longest, from, to)});
    }
    auto range_text = [](const CountRange& r) {
        return r.min == r.max ? fmt::format("{}", r.min) : fmt::format("{}..{}", r.min, r.max);
    };
    if (e.counts.linked) {
        out.push_back({"linked agents " + range_text(*e.counts.linked),
                       e.counts.linked->contains(linked), fmt::format("{} linked", linked)});
    }
    if (e.counts.unlinked) {
        int unlinked = world.size() - linked;
        out.push_back({"unlinked agents " + range_text(*e.counts.unlinked),
                       e.counts.unlinked->contains(unlinked),
                       fmt::format("{} unlinked", unlinked)});
    }
    for (const RoleCount& rc : e.counts.roles) {
        int role = find_index(p.module.roles, rc.role);
        auto n = std::count(roles.begin(), roles.end(), static_cast<std::uint8_t>(role));
        out.push_back({fmt::format("role {} {}", rc.role, range_text(rc.range)),
                       rc.range.contains(n), fmt::format("{} agents", n)});
    }
    for (const StateCount& sc : e.counts.states) {
        int slot = -1;
        for (std::size_t s = 0; s < p.module.slots.size(); ++s) {
            if (p.module.slots[s].name == sc.state) {
                slot = static_cast<int>(s);
            }
        }
        std::string why; // checked in prepare_experiment
        std::int32_t want =
            state_value(p.module.slots[static_cast<std::size_t>(slot)], sc.value, why).value_or(0);
        int n = 0;
        for (int a = 0; a < world.size(); ++a) {
            n += world.agent(a).slot(slot) == want ? 1 : 0;
        }
        out.push_back({fmt::format("state {} = {}: {}", sc.state, sc.value, range_text(sc.range)),
                       sc.range.contains(n), fmt::format("{} agents", n)});
    }
    return out;
}

bool all_pass(const std::vector<CheckResult>& checks) {
    return std::all_of(checks.begin(), checks.end(), [](const CheckResult& c) { return c.passed; });
}

} // namespace

namespace {

// The overseer's view of what changed in the last step: each agent's gradient values, source
// flags and links before and after it, and the messages it sent during it.
class EventMonitor {
  public:
    EventMonitor(const PreparedExperiment& p, const std::vector<std::uint8_t>& roles,
                 const World& world)
        : p_(p), roles_(roles) {
        snapshot(world, now_);
    }

    void observe(const World& world) {
        std::swap(before_, now_);
        snapshot(world, now_);
        world_ = &world;
    }

    // Whether any of `timer`'s events happened in the last step.
    bool any(const OverseerTimer& timer) const {
        for (const EventWatch& w : timer.watches) {
            if (happened(w)) {
                return true;
            }
        }
        return false;
    }

  private:
    struct Snapshot {
        std::vector<std::int32_t> values;              // agent-major, per gradient
        std::vector<std::int32_t> sources;             // agent-major, per gradient
        std::vector<std::vector<std::uint32_t>> links; // per agent: peer << 8 | port, sorted
    };

    void snapshot(const World& world, Snapshot& s) const {
        const auto& gradients = p_.module.gradients;
        s.values.clear();
        s.sources.clear();
        s.links.resize(static_cast<std::size_t>(world.size()));
        for (int a = 0; a < world.size(); ++a) {
            const core::Agent& agent = world.agent(a);
            for (const auto& g : gradients) {
                s.values.push_back(agent.slot(g.value_slot));
                s.sources.push_back(agent.slot(g.source_slot));
            }
            auto& links = s.links[static_cast<std::size_t>(a)];
            links.clear();
            for (int l = 0; l < agent.link_count(); ++l) {
                links.push_back(static_cast<std::uint32_t>(agent.link(l).peer) << 8 |
                                agent.link(l).port);
            }
            std::sort(links.begin(), links.end());
        }
    }

    static bool limited_to(const EventWatch& w, int index) {
        return w.indices.empty() ||
               std::find(w.indices.begin(), w.indices.end(), index) != w.indices.end();
    }

    // A link of `from` missing in `to`, on a port the watch counts.
    static bool link_missing(const EventWatch& w, const std::vector<std::uint32_t>& from,
                             const std::vector<std::uint32_t>& to) {
        for (std::uint32_t link : from) {
            if (limited_to(w, static_cast<int>(link & 0xFF)) &&
                !std::binary_search(to.begin(), to.end(), link)) {
                return true;
            }
        }
        return false;
    }

    bool happened(const EventWatch& w) const {
        if (world_ == nullptr) {
            return false;
        }
        const std::size_t gradients = p_.module.gradients.size();
        for (std::size_t a = 0; a < roles_.size(); ++a) {
            if (w.role >= 0 && roles_[a] != w.role) {
                continue;
            }
            switch (w.event) {
            case OverseerEvent::GradientChanged:
            case OverseerEvent::SourceMoved: {
                const auto& was =
                    w.event == OverseerEvent::GradientChanged ? before_.values : before_.sources;
                const auto& is =
                    w.event == OverseerEvent::GradientChanged ? now_.values : now_.sources;
                for (std::size_t g = 0; g < gradients; ++g) {
                    if (limited_to(w, static_cast<int>(g)) &&
                        was[a * gradients + g] != is[a * gradients + g]) {
                        return true;
                    }
                }
                break;
            }
            case OverseerEvent::LinkFormed:
                if (link_missing(w, now_.links[a], before_.links[a])) {
                    return true;
                }
                break;
            case OverseerEvent::LinkBroken:
                if (link_missing(w, before_.links[a], now_.links[a])) {
                    return true;
                }
                break;
            case OverseerEvent::Message: {
                const core::Agent& agent = world_->agent(static_cast<int>(a));
                for (int m = 0; m < agent.outbox_size(); ++m) {
                    const core::Message& message = agent.outbox(m);
                    if (message.kind == core::MessageKind::User && limited_to(w, message.code)) {
                        return true;
                    }
                }
                break;
            }
            }
        }
        return false;
    }

    const PreparedExperiment& p_;
    const std::vector<std::uint8_t>& roles_;
    const World* world_ = nullptr;
    Snapshot before_, now_;
};

} // namespace

RunResult run_experiment(const PreparedExperiment& p, std::uint64_t seed,
                         std::unique_ptr<World>& world, const RunObserver& observer) {
    auto start = std::chrono::steady_clock::now();
    WorldConfig config = p.world;
    config.seed = static_cast<std::uint32_t>(seed);
    std::vector<AgentSetup> agents = place_robots(p, seed);
    std::vector<std::uint8_t> roles;
    for (const auto& a : agents) {
        roles.push_back(a.role);
    }
    world = std::make_unique<World>(*p.program, *p.code, config, agents);
    world->set_profiling(observer.timed);
    RunResult result{seed, 0, {}, {}, {}, false, {}, std::nullopt, 0, {}};
    std::int64_t observed = -1; // the last step `observer.observe` saw
    auto observe = [&](std::int64_t step) {
        if (observer.observe && step != observed) {
            observer.observe(*world, step);
            observed = step;
        }
    };
    observe(0);
    // The overseer: quiet timers, each restarted by its events; the end timer is armed once
    // the last phase change has fired. It observes the world and sets phases, nothing else.
    EventMonitor monitor(p, roles, *world);
    std::size_t next_phase = 0;
    std::int64_t phase_quiet_since = 0;
    bool end_armed = p.phase_timers.empty();
    std::int64_t end_quiet_since = 0;
    const std::size_t blocks = p.experiment.expectations.size();
    std::vector<std::optional<std::int64_t>> holding_since(blocks);
    for (std::int64_t step = 0; step < p.experiment.steps; ++step) {
        if (next_phase < p.phase_timers.size() &&
            step - phase_quiet_since >= p.phase_timers[next_phase].after_quiet) {
            const OverseerTimer& timer = p.phase_timers[next_phase];
            world->set_phase(static_cast<std::uint8_t>(timer.phase));
            result.overseer.phase_changes.emplace_back(
                p.module.phases[static_cast<std::size_t>(timer.phase)], step);
            phase_quiet_since = step;
            ++next_phase;
            if (next_phase == p.phase_timers.size()) {
                end_armed = true;
                end_quiet_since = step;
            }
        }
        if (end_armed && p.end_timer && step - end_quiet_since >= p.end_timer->after_quiet) {
            result.overseer.ended_by_timer = true;
            break;
        }
        world->step();
        result.steps = step + 1;
        monitor.observe(*world);
        if (next_phase < p.phase_timers.size() && monitor.any(p.phase_timers[next_phase])) {
            phase_quiet_since = step + 1;
        }
        if (end_armed && p.end_timer && monitor.any(*p.end_timer)) {
            end_quiet_since = step + 1;
        }
        if (observer.every > 0 && (step + 1) % observer.every == 0) {
            observe(step + 1);
        }
        if (observer.progress && observer.progress_every > 0 &&
            (step + 1) % observer.progress_every == 0) {
            observer.progress(step + 1);
        }
        if ((step + 1) % 10 == 0 || step + 1 == p.experiment.steps ||
            (p.end_timer && end_armed && step + 1 - end_quiet_since >= p.end_timer->after_quiet)) {
            for (std::size_t e = 0; e < blocks; ++e) {
                const bool holds = all_pass(check(p, *world, p.experiment.expectations[e], roles));
                if (holds && !holding_since[e]) {
                    holding_since[e] = step + 1;
                } else if (!holds) {
                    holding_since[e].reset();
                }
            }
        }
    }
    observe(result.steps);
    for (int s = 0; s < static_cast<int>(Stage::Count); ++s) {
        result.stage_seconds[static_cast<std::size_t>(s)] =
            static_cast<double>(world->stage_nanoseconds()[static_cast<std::size_t>(s)]) * 1e-9;
    }
    result.passed = true;
    result.settled_at = blocks > 0 ? std::optional<std::int64_t>(0) : std::nullopt;
    for (std::size_t b = 0; b < blocks; ++b) {
        const Expectation& e = p.experiment.expectations[b];
        const std::optional<std::int64_t>& since = holding_since[b];
        std::vector<CheckResult> checks = check(p, *world, e, roles);
        if (e.settled_by) {
            bool ok = since && *since <= *e.settled_by;
            checks.push_back({fmt::format("settled by step {}", *e.settled_by), ok,
                              since ? fmt::format("settled at step {}", *since) : "never settled"});
        }
        if (e.settled_after) {
            bool ok = since && *since >= *e.settled_after;
            checks.push_back({fmt::format("settled after step {}", *e.settled_after), ok,
                              since ? fmt::format("settled at step {}", *since) : "never settled"});
        }
        result.settled_at_block.push_back(since);
        result.settled_at = result.settled_at && since
                                ? std::optional(std::max(*result.settled_at, *since))
                                : std::nullopt;
        result.expectations_passed.push_back(all_pass(checks));
        result.passed = result.passed && all_pass(checks);
        result.checks.insert(result.checks.end(), checks.begin(), checks.end());
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

namespace {

// A role's name as the genome declares it; a genome without roles has the one role "agent".
std::string role_name(const PreparedExperiment& p, int role) {
    return p.module.roles.empty() ? std::string("agent")
                                  : p.module.roles[static_cast<std::size_t>(role)];
}

// A phase's name; a genome without phases is in the one phase "main".
std::string phase_name(const PreparedExperiment& p, int phase) {
    return static_cast<std::size_t>(phase) < p.module.phases.size()
               ? p.module.phases[static_cast<std::size_t>(phase)]
               : std::string("main");
}

// Every link, from the agent that grew it (on its P.out) to the one it recruited.
nlohmann::json links_json(const PreparedExperiment& p, const World& world) {
    nlohmann::json links = nlohmann::json::array();
    for (int a = 0; a < world.size(); ++a) {
        const core::Agent& core = world.agent(a);
        for (int l = 0; l < core.link_count(); ++l) {
            if (core.link(l).end == 1) {
                links.push_back({{"port", p.module.ports[core.link(l).port].name},
                                 {"from", a},
                                 {"to", core.link(l).peer}});
            }
        }
    }
    return links;
}

} // namespace

std::string summary_json(const PreparedExperiment& p, const World& world, const RunResult& run) {
    nlohmann::json out;
    out["experiment"] = p.experiment.name;
    out["genome"] = p.module.name;
    out["seed"] = run.seed;
    out["steps"] = run.steps;
    out["seconds"] = run.seconds;
    out["passed"] = run.passed;
    out["settled_at"] = run.settled_at ? nlohmann::json(*run.settled_at) : nlohmann::json(nullptr);
    out["world_hash"] = fmt::format("{:016x}", world.hash());
    out["overseer"]["phase_changes"] = nlohmann::json::array();
    for (const auto& [phase, step] : run.overseer.phase_changes) {
        out["overseer"]["phase_changes"].push_back({{"phase", phase}, {"step", step}});
    }
    out["overseer"]["ended_by"] = run.overseer.ended_by_timer ? "end timer" : "steps";
    nlohmann::json& timings = out["timings"];
    timings["seconds"] = run.seconds;
    timings["robot_steps_per_second"] =
        run.seconds > 0 ? static_cast<double>(run.steps) * world.size() / run.seconds : 0.0;
    timings["stages"] = nlohmann::json::object();
    for (int s = 0; s < static_cast<int>(Stage::Count); ++s) {
        timings["stages"][stage_name(static_cast<Stage>(s))] =
            run.stage_seconds[static_cast<std::size_t>(s)];
    }
    out["expectations"] = nlohmann::json::array();
    out["agents"] = nlohmann::json::array();
    for (const auto& c : run.checks) {
        out["expectations"].push_back(
            {{"check", c.what}, {"passed", c.passed}, {"detail", c.detail}});
    }
    for (int a = 0; a < world.size(); ++a) {
        nlohmann::json agent{{"id", a},
                             {"role", role_name(p, world.role(a))},
                             {"x", world.x(a)},
                             {"y", world.y(a)},
                             {"heading", world.heading(a)},
                             {"phase", phase_name(p, world.agent(a).phase())}};
        nlohmann::json state;
        for (std::size_t s = 0; s < p.module.slots.size(); ++s) {
            std::int32_t v = world.agent(a).slot(static_cast<int>(s));
            const auto& members = p.module.slots[s].members;
            state[p.module.slots[s].name] =
                v == isa::undefined_value ? nlohmann::json(nullptr)
                : v >= 0 && static_cast<std::size_t>(v) < members.size()
                    ? nlohmann::json(members[static_cast<std::size_t>(v)]) // an enum member
                    : nlohmann::json(v);
        }
        agent["state"] = state;
        out["agents"].push_back(agent);
    }
    out["links"] = links_json(p, world);
    return out.dump(2) + "\n";
}

std::string trace_header(const PreparedExperiment& p, std::uint64_t seed) {
    nlohmann::json header{
        {"experiment", p.experiment.name}, {"genome", p.module.name}, {"seed", seed}};
    for (const auto& slot : p.module.slots) {
        header["slots"].push_back(slot.name);
    }
    header["roles"] = nlohmann::json::array();
    for (const auto& role : p.module.roles) {
        header["roles"].push_back(role);
    }
    header["phases"] = nlohmann::json::array();
    for (const auto& phase : p.module.phases) {
        header["phases"].push_back(phase);
    }
    return header.dump() + "\n";
}

std::string trace_line(const PreparedExperiment& p, const World& world, std::int64_t step) {
    nlohmann::json line{{"step", step}};
    for (int a = 0; a < world.size(); ++a) {
        const core::Agent& core = world.agent(a);
        nlohmann::json slots = nlohmann::json::array();
        for (int s = 0; s < static_cast<int>(p.module.slots.size()); ++s) {
            std::int32_t v = core.slot(s);
            slots.push_back(v == isa::undefined_value ? nlohmann::json(nullptr)
                                                      : nlohmann::json(v));
        }
        line["agents"].push_back({{"id", a},
                                  {"role", role_name(p, world.role(a))},
                                  {"x", std::round(world.x(a) * 1000) / 1000},
                                  {"y", std::round(world.y(a) * 1000) / 1000},
                                  {"heading", std::round(world.heading(a) * 1000) / 1000},
                                  {"phase", core.phase()},
                                  {"links", core.link_count()},
                                  {"slots", slots}});
    }
    line["links"] = links_json(p, world);
    return line.dump() + "\n";
}

namespace {

constexpr int colour_values = 10; // the most values a state may have to colour robots by

// The name picture_svg's legend gives a value of a slot it colours by.
std::string value_name(const ir::Slot& slot, std::int32_t value) {
    if (!slot.members.empty() && value >= 0 &&
        static_cast<std::size_t>(value) < slot.members.size()) {
        return slot.members[static_cast<std::size_t>(value)];
    }
    if (slot.members.empty() && slot.low == 0 && slot.high == 1) {
        return value != 0 ? "true" : "false";
    }
    return std::to_string(value);
}

} // namespace

int colour_slot(const PreparedExperiment& p, const std::string& name, std::string& error) {
    std::vector<std::string> states;
    for (std::size_t s = 0; s < p.module.slots.size(); ++s) {
        const ir::Slot& slot = p.module.slots[s];
        if (slot.kind != ir::SlotKind::State ||
            static_cast<std::int64_t>(slot.high) - slot.low >= colour_values) {
            continue;
        }
        if (slot.name == name) {
            return static_cast<int>(s);
        }
        states.push_back(slot.name);
    }
    const bool exists = std::any_of(p.module.slots.begin(), p.module.slots.end(),
                                    [&](const ir::Slot& slot) { return slot.name == name; });
    error = fmt::format(
        "--colour-by {}: {}{}", name,
        exists ? fmt::format("'{}' is not a state of at most {} values", name, colour_values)
               : fmt::format("genome '{}' has no state '{}'", p.module.name, name),
        did_you_mean_or_list(name, states, "it can colour by", "it has no state to colour by"));
    return -1;
}

std::string picture_svg(const PreparedExperiment& p, const World& world, int colour_slot) {
    // Robots are filled by role (or a state's value), links drawn by port: two palettes with no
    // colour in common.
    static const char* role_colours[colour_values] = {"#d62728", "#7f7f7f", "#1f77b4", "#2ca02c",
                                                      "#9467bd", "#8c564b", "#aec7e8", "#98df8a",
                                                      "#ff9896", "#c5b0d5"};
    static const char* port_colours[] = {"#ff7f0e", "#17becf", "#e377c2", "#bcbd22", "#000000"};
    const double w = p.world.arena_width, h = p.world.arena_height;
    const double r = p.world.robot.radius;
    const std::size_t ports = p.module.ports.size();
    const ir::Slot* by =
        colour_slot >= 0 ? &p.module.slots[static_cast<std::size_t>(colour_slot)] : nullptr;
    // The fills, and the legend's name of each: the roles, or the state's values.
    const std::size_t fills = by != nullptr ? static_cast<std::size_t>(by->high - by->low + 1)
                                            : std::max<std::size_t>(p.module.roles.size(), 1);
    auto fill_name = [&](std::size_t k) {
        return by != nullptr ? fmt::format("{} = {}", by->name,
                                           value_name(*by, by->low + static_cast<std::int32_t>(k)))
                             : role_name(p, static_cast<int>(k));
    };
    auto fill_of = [&](int a) {
        return by != nullptr ? static_cast<std::size_t>(world.agent(a).slot(colour_slot) - by->low)
                             : static_cast<std::size_t>(world.role(a));
    };
    // The legend, right of the arena: a row per role, then a row per port.
    const double row = std::max(w, h) / 24, legend_w = (by != nullptr ? 11 : 8) * row;
    std::string out = fmt::format(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"{} {} {} {}\" width=\"900\" "
        "height=\"{}\">\n",
        -w / 2, -h / 2, w + legend_w, h, static_cast<int>(900 * h / (w + legend_w)));
    out += "<defs>\n";
    for (std::size_t k = 0; k < ports; ++k) {
        out +=
            fmt::format("<marker id=\"port{}\" viewBox=\"0 0 10 10\" refX=\"10\" refY=\"5\" "
                        "markerWidth=\"2.5\" markerHeight=\"2.5\" orient=\"auto\"><path d=\"M 0 0 "
                        "L 10 5 L 0 10 z\" fill=\"{}\"/></marker>\n",
                        k, port_colours[k % 5]);
    }
    out += "</defs>\n";
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"white\" "
                       "stroke=\"black\" stroke-width=\"{}\"/>\n",
                       -w / 2, -h / 2, w, h, w / 400);
    for (auto [a, b] : world.edges()) {
        out += fmt::format(
            "<line x1=\"{:.3f}\" y1=\"{:.3f}\" x2=\"{:.3f}\" y2=\"{:.3f}\" stroke=\"#cccccc\" "
            "stroke-width=\"{:.3f}\"/>\n",
            world.x(a), -world.y(a), world.x(b), -world.y(b), w / 800);
    }
    // A link is drawn from the agent that grew it (its port's owner) to the one it recruited,
    // ending at the recruit's rim in an arrowhead.
    for (int a = 0; a < world.size(); ++a) {
        const core::Agent& core = world.agent(a);
        for (int l = 0; l < core.link_count(); ++l) {
            if (core.link(l).end != 1) {
                continue;
            }
            const int b = core.link(l).peer;
            const int port = core.link(l).port;
            const double dx = world.x(b) - world.x(a), dy = world.y(b) - world.y(a);
            const double length = std::hypot(dx, dy);
            const double shorten = length > 2 * r ? r / length : 0;
            out += fmt::format(
                "<line x1=\"{:.3f}\" y1=\"{:.3f}\" x2=\"{:.3f}\" y2=\"{:.3f}\" stroke=\"{}\" "
                "stroke-width=\"{:.3f}\" marker-end=\"url(#port{})\"><title>{} link {} -> "
                "{}</title></line>\n",
                world.x(a), -world.y(a), world.x(b) - dx * shorten, -(world.y(b) - dy * shorten),
                port_colours[port % 5], r / 2, port,
                p.module.ports[static_cast<std::size_t>(port)].name, a, b);
        }
    }
    for (int a = 0; a < world.size(); ++a) {
        const std::size_t fill = fill_of(a);
        out += fmt::format(
            "<circle cx=\"{:.3f}\" cy=\"{:.3f}\" r=\"{:.3f}\" fill=\"{}\" fill-opacity=\"0.8\" "
            "stroke=\"black\" stroke-width=\"{:.3f}\"><title>agent {} ({}{})</title></circle>\n",
            world.x(a), -world.y(a), r, role_colours[fill % colour_values], w / 800, a,
            role_name(p, world.role(a)), by != nullptr ? ", " + fill_name(fill) : "");
    }
    // The legend.
    const double lx = w / 2 + row, font = row * 0.6;
    double ly = -h / 2 + row;
    out += fmt::format("<g font-family=\"sans-serif\" font-size=\"{:.3f}\">\n", font);
    for (std::size_t k = 0; k < fills; ++k, ly += row) {
        out += fmt::format("<circle cx=\"{:.3f}\" cy=\"{:.3f}\" r=\"{:.3f}\" fill=\"{}\" "
                           "stroke=\"black\" stroke-width=\"{:.3f}\"/><text x=\"{:.3f}\" "
                           "y=\"{:.3f}\">{}</text>\n",
                           lx, ly, row / 3, role_colours[k % colour_values], w / 800,
                           lx + row / 2 + row / 4, ly + font / 3, fill_name(k));
    }
    for (std::size_t k = 0; k < ports; ++k, ly += row) {
        out += fmt::format("<line x1=\"{:.3f}\" y1=\"{:.3f}\" x2=\"{:.3f}\" y2=\"{:.3f}\" "
                           "stroke=\"{}\" stroke-width=\"{:.3f}\" marker-end=\"url(#port{})\"/>"
                           "<text x=\"{:.3f}\" y=\"{:.3f}\">port {}</text>\n",
                           lx - row / 3, ly, lx + row / 3, ly, port_colours[k % 5], r / 2, k,
                           lx + row / 2 + row / 4, ly + font / 3, p.module.ports[k].name);
    }
    out += fmt::format("<line x1=\"{:.3f}\" y1=\"{:.3f}\" x2=\"{:.3f}\" y2=\"{:.3f}\" "
                       "stroke=\"#cccccc\" stroke-width=\"{:.3f}\"/><text x=\"{:.3f}\" "
                       "y=\"{:.3f}\">neighbours</text>\n</g>\n",
                       lx - row / 3, ly, lx + row / 3, ly, w / 200, lx + row / 2 + row / 4,
                       ly + font / 3);
    return out + "</svg>\n";
}

} // namespace devo::sim
