// Binding an experiment to its genome, compiled through the pipeline.
#include "experiment/binding.h"

#include "compiler/pipeline.h"
#include "support/suggest.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <variant>

namespace devo::experiment {

using namespace sim; // the world the experiments run in

int find_index(const std::vector<std::string>& names, const std::string& name) {
    auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::optional<std::int32_t> state_value(const ir::Slot& slot, const std::string& text,
                                        std::string& why) {
    if (slot.kind == ir::SlotKind::PortEnd) { // core::PortState's values, by the genome's words
        static_assert(static_cast<int>(core::PortState::Closed) == 0 &&
                      static_cast<int>(core::PortState::Open) == 1 &&
                      static_cast<int>(core::PortState::Busy) == 2);
        static const std::vector<std::string> port_states = {"closed", "open", "busy"};
        int state = find_index(port_states, text);
        if (state < 0) {
            why = fmt::format("port end '{}' is closed, open or busy, not '{}'{}", slot.name, text,
                              did_you_mean(text, port_states));
            return std::nullopt;
        }
        return state;
    }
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

std::pair<int, std::int32_t> resolve_state(const ir::Module& module, const StateCount& state) {
    for (std::size_t s = 0; s < module.slots.size(); ++s) {
        if (module.slots[s].name == state.state) {
            std::string why;
            return {static_cast<int>(s),
                    state_value(module.slots[s], state.value, why).value_or(0)};
        }
    }
    return {-1, 0};
}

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
    CompiledGenome genome = compile_file(experiment.genome_path);
    if (!genome.complete()) {
        genome_report = render(*genome.diagnostics);
        diagnostics.error(experiment.genome_location, "genome-errors",
                          "genome '{}' does not check clean", experiment.genome);
        return std::nullopt;
    }
    out.module = std::move(genome.module);
    out.image = std::move(genome.image);
    out.program = std::move(genome.program);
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
    out.world.neighbourhood = experiment.neighbourhood.model;
    out.world.cutoff = experiment.neighbourhood.cutoff > 0
                           ? experiment.neighbourhood.cutoff
                           : sim::default_cutoff_diameters * experiment.robot.diameter;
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
        std::vector<const StateCount*> states;
        for (const StateCount& sc : e.counts.states) {
            states.push_back(&sc);
        }
        for (const AgentGroup& group : e.groups) {
            if (group.role && find_index(out.module.roles, *group.role) < 0) {
                diagnostics.error(group.role_location, "unknown-role",
                                  "genome '{}' has no role '{}'{}", out.module.name, *group.role,
                                  did_you_mean(*group.role, out.module.roles));
            }
            for (const StateCount& sc : group.states) {
                states.push_back(&sc);
            }
        }
        for (const StateCount* state : states) {
            const StateCount& sc = *state;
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

} // namespace devo::experiment
