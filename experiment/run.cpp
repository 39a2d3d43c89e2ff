// Running one seed of an experiment: placement, the overseer's timers, settling, the checks.
#include "experiment/run.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <set>

namespace devo::experiment {

using namespace sim; // the world the experiments run in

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
                const bool holds =
                    all_pass(check_phenotype(p, *world, p.experiment.expectations[e], roles));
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
        std::vector<CheckResult> checks = check_phenotype(p, *world, e, roles);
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

} // namespace devo::experiment
