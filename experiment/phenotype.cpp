// Phenotype checks: structures grown over links, counts by role and state, and the shape checks.
#include "experiment/phenotype.h"

#include "experiment/shape.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <set>

namespace devo::experiment {

using namespace sim; // the world the experiments run in

namespace {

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

} // namespace

std::vector<CheckResult> check_phenotype(const PreparedExperiment& p, const World& world,
                                         const Expectation& e,
                                         const std::vector<std::uint8_t>& roles) {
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
    for (CheckResult& shape : check_shape(p, world, e, roles)) {
        out.push_back(std::move(shape));
    }
    for (const StateCount& sc : e.counts.states) {
        auto [slot, want] = resolve_state(p.module, sc);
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

} // namespace devo::experiment
