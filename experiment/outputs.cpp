// What a run writes: the JSON summary, the JSON Lines trace and the SVG picture.
#include "experiment/outputs.h"

#include "support/suggest.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace devo::experiment {

using namespace sim; // the world the experiments run in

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

} // namespace devo::experiment
