// The host simulator's step: neighbourhood, sense, genome (every agent core), physics.
#include "runtime/sim/world.h"

#include "runtime/core/hash.h"
#include "runtime/sim/geometry.h"
#include "runtime/sim/neighbourhood.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace devo::sim {

namespace {

using geometry::fast_atan2;
using geometry::from_bau;
using geometry::to_bau;
using geometry::two_pi;
using geometry::wrap;

std::uint32_t next_random(std::uint32_t& state) {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
}

} // namespace

const char* stage_name(Stage stage) {
    switch (stage) {
    case Stage::Neighbourhood:
        return "neighbourhood";
    case Stage::Sense:
        return "sense";
    case Stage::Genome:
        return "genome";
    case Stage::Physics:
        return "physics";
    case Stage::Count:
        break;
    }
    return "?";
}

World::World(const core::Program& program, const core::GenomeCode& code, WorldConfig config,
             const std::vector<AgentSetup>& agents)
    : program_(program), config_(std::move(config)), agents_(agents.size()) {
    if (config_.params.empty()) {
        for (int i = 0; i < program.param_count; ++i) {
            config_.params.push_back(program.params[i].value);
        }
    }
    for (std::size_t i = 0; i < agents.size(); ++i) {
        x_.push_back(agents[i].x);
        y_.push_back(agents[i].y);
        heading_.push_back(agents[i].heading);
        roles_.push_back(agents[i].role);
        cos_.push_back(std::cos(agents[i].heading));
        sin_.push_back(std::sin(agents[i].heading));
        random_.push_back(
            ((config_.seed * 2654435761u) ^ (static_cast<std::uint32_t>(i) * 40503u)) | 1u);
        agents_[i].start(program, code, static_cast<core::AgentId>(i), agents[i].role, config_.seed,
                         config_.params.data());
        commands_.push_back(agents_[i].motion());
        pulls_.push_back(agents_[i].spring_pull());
    }
    geometry_ = core::needs_neighbour_geometry(program);
    {
        // A proximity sensor sees a body whose nearest point is within `sensor_reach_` of this
        // robot's centre (proximity_sensors). The grid must hold every such robot after it drove
        // one step, and every pair that may touch after both drove. (A pair that the collision
        // rounds' pushes bring together from further is pushed apart the next step.)
        const RobotModel& r = config_.robot;
        const double drive = r.speed * r.step_seconds;
        sensor_reach_ = r.radius + r.sensor_range;
        sensed_range_ = sensor_reach_ + r.radius + drive;
        touch_range_ = 2 * r.radius + 2 * drive;
    }
    record_words_ = program.broadcast_words();
    records_.assign(agents_.size() * static_cast<std::size_t>(record_words_), 0);
    record_changed_in_.assign(agents_.size(), 0);
    unchanged_.assign(agents_.size(), 0);
    replays_unchanged_ = DEVO_STEP_MEMO && !core::reads_neighbour_geometry(program);
    links_above_.assign(agents_.size() * core::CoreLimits::links, 0);
    links_above_count_.assign(agents_.size(), 0);
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        keep_record(i);
    }
    refresh_neighbourhood();
    workers_ = std::make_unique<Workers>(std::max(config_.threads, 1)); // one: none started
    parts_.resize(static_cast<std::size_t>(workers_->parts()));
}

World::~World() = default;

std::uint64_t World::unchanged_steps() const {
    std::uint64_t total = 0;
    for (const Part& part : parts_) {
        total += part.unchanged_steps;
    }
    return total;
}

void World::keep_record(std::size_t i) {
    std::uint64_t* kept = records_.data() + i * static_cast<std::size_t>(record_words_);
    const std::uint8_t* record = agents_[i].record();
    std::uint64_t diff = 0;
    for (int w = 0; w < record_words_; ++w) {
        const std::uint64_t word = core::detail::load_le64(record + 8 * w);
        diff |= word ^ kept[w];
        kept[w] = word;
    }
    if (diff != 0) {
        record_changed_in_[i] = steps_;
    }
}

// The peers of agent i's links with higher ids (each link once, for refresh_neighbourhood).
void World::keep_links(std::size_t i) {
    const core::Agent& agent = agents_[i];
    std::uint8_t count = 0;
    for (int l = 0; l < agent.link_count(); ++l) {
        const int peer = agent.link(l).peer;
        if (peer > static_cast<int>(i) && static_cast<std::size_t>(peer) < agents_.size()) {
            links_above_[i * core::CoreLimits::links + count++] = peer;
        }
    }
    links_above_count_[i] = count;
}

void World::set_phase(std::uint8_t phase) {
    for (auto& agent : agents_) {
        agent.set_phase(phase);
    }
}

void World::refresh_neighbourhood() {
    if (config_.neighbourhood == NeighbourhoodModel::TrimmedDelaunay) {
        trimmed_delaunay(x_, y_, config_.cutoff, edges_, delaunay_state_);
    } else {
        unit_disk(x_, y_, config_.cutoff, edges_);
    }
    if (!std::is_sorted(edges_.begin(), edges_.end())) {
        std::sort(edges_.begin(), edges_.end());
    }
    if (config_.linked_always) {
        // Each link the graph does not hold already (links_above_: taken as the agents ran),
        // found in one pass along the sorted edges (agent i's edges to higher ids are one run),
        // then merged in.
        extra_edges_.clear();
        std::size_t run = 0;
        for (std::size_t i = 0; i < agents_.size(); ++i) {
            const int a = static_cast<int>(i);
            while (run < edges_.size() && edges_[run].first < a) {
                ++run;
            }
            std::size_t end = run;
            while (end < edges_.size() && edges_[end].first == a) {
                ++end;
            }
            for (std::uint8_t l = 0; l < links_above_count_[i]; ++l) {
                const int b = links_above_[i * core::CoreLimits::links + l];
                bool held = false;
                for (std::size_t k = run; k < end; ++k) {
                    held = held || edges_[k].second == b;
                }
                if (!held) {
                    extra_edges_.emplace_back(a, b);
                }
            }
        }
        if (!extra_edges_.empty()) {
            std::sort(extra_edges_.begin(), extra_edges_.end());
            merged_edges_.resize(edges_.size() + extra_edges_.size());
            std::merge(edges_.begin(), edges_.end(), extra_edges_.begin(), extra_edges_.end(),
                       merged_edges_.begin());
            edges_.swap(merged_edges_);
        }
    }
    // Adjacency in one flat array (CSR). With the edges sorted, each agent's neighbours come
    // out in id order: first those below it (edges (x, i)), then those above (edges (i, y)).
    const std::size_t n = agents_.size();
    adjacency_start_.assign(n + 1, 0);
    for (auto [a, b] : edges_) {
        ++adjacency_start_[static_cast<std::size_t>(a) + 1];
        ++adjacency_start_[static_cast<std::size_t>(b) + 1];
    }
    for (std::size_t i = 0; i < n; ++i) {
        adjacency_start_[i + 1] += adjacency_start_[i];
    }
    adjacency_.resize(2 * edges_.size());
    std::vector<int>& fill = scratch_fill_;
    fill.assign(adjacency_start_.begin(), adjacency_start_.end() - 1);
    for (std::size_t e = 0; e < edges_.size(); ++e) {
        auto [a, b] = edges_[e];
        int k = static_cast<int>(e);
        adjacency_[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = {b, k, false};
        adjacency_[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = {a, k, true};
    }
    edge_angle_.resize(edges_.size());
    edge_distance_.resize(edges_.size());
}

// The geometry of edges begin .. end - 1 (sense), several at a time where it can.
void World::edge_geometries(std::size_t begin, std::size_t end) {
    std::size_t at = begin;
    for (; at + geometry::lanes <= end; at += geometry::lanes) {
        // Built whole, in registers (geometry::build): lanes written one at a time go through
        // memory, and the vector's load then waits for every store (a store-forwarding stall
        // per edge pair, which cost more than the geometry itself).
        const auto a = [&](std::size_t k) {
            return static_cast<std::size_t>(edges_[at + k].first);
        };
        const auto b = [&](std::size_t k) {
            return static_cast<std::size_t>(edges_[at + k].second);
        };
        const geometry::Doubles dx =
            geometry::build([&](std::size_t k) { return x_[b(k)] - x_[a(k)]; });
        const geometry::Doubles dy =
            geometry::build([&](std::size_t k) { return y_[b(k)] - y_[a(k)]; });
        geometry::Edge out[geometry::lanes];
        geometry::edges(dx, dy, out);
        for (int k = 0; k < geometry::lanes; ++k) {
            edge_angle_[at + static_cast<std::size_t>(k)] = out[k].angle;
            edge_distance_[at + static_cast<std::size_t>(k)] = out[k].distance;
        }
    }
    for (; at < end; ++at) {
        const geometry::Edge out = edge_geometry(at);
        edge_angle_[at] = out.angle;
        edge_distance_[at] = out.distance;
    }
}

// Each agent's neighbour table (nearest first when over capacity, then by id) with the
// records published last step, and the messages sent last step to agents now in contact.
void World::sense() {
    // mail_ holds last step's outboxes, gathered in agent order as the agents ran.
    // The geometry of each edge once: its length, and its direction from the first end (the
    // second end sees the first half a turn the other way).
    // A program that reads no geometry (no spring, no n.dist or n.angle) is given none.
    if (geometry_) {
        workers_->run(edges_.size(), [this](int, std::size_t begin, std::size_t end) {
            edge_geometries(begin, end);
        });
    }
    // Genome messages and link requests need contact; link answers and handovers do not
    // (agent.h). Delivered first: an agent with mail is not unchanged.
    for (const auto& m : mail_) {
        bool relayed = core::delivered_out_of_contact(m.kind);
        if (m.to < agents_.size() && (relayed || adjacent(m.from, m.to))) {
            agents_[m.to].deliver(m);
        }
    }
    workers_->run(agents_.size(), [this](int part, std::size_t begin, std::size_t end) {
        sense_agents(part, begin, end);
    });
}

// Agents begin .. end - 1 of the sense stage: each one's table (and its records) from the
// neighbourhood, written in place; `part` names the caller's scratch.
void World::sense_agents(int part, std::size_t begin, std::size_t end) {
    const int record_bytes = program_.broadcast_bytes();
    std::vector<core::Neighbour>& nearest = parts_[static_cast<std::size_t>(part)].table;
    for (std::size_t i = begin; i < end; ++i) {
        const auto first = static_cast<std::size_t>(adjacency_start_[i]);
        const auto count = static_cast<std::size_t>(adjacency_start_[i + 1]) - first;
        const std::int32_t heading = to_bau(heading_[i]);
        const bool over = count > static_cast<std::size_t>(core::CoreLimits::neighbours);
        core::Agent& agent = agents_[i];
        // Adjacency k's bearing, relative to this agent's heading, and length.
        auto place = [&](std::size_t k, auto& n) {
            const Adjacent& adjacent = adjacency_[first + k];
            const auto e = static_cast<std::size_t>(adjacent.edge);
            n.angle = fixed::wrap_angle(edge_angle_[e] +
                                        (adjacent.reversed ? fixed::half_turn : 0) - heading);
            n.distance = edge_distance_[e];
        };
#if DEVO_STEP_MEMO
        unchanged_[i] = 0;
        if (replays_unchanged_ && !refreshed_ && !over && agent.resting() &&
            agent.inbox_size() == 0) {
            // Last step's table is this step's if no neighbour's record changed in last step
            // (steps_ - 1): between refreshes the neighbours are the same, in the same order.
            bool changed = false; // without a branch per neighbour
            for (std::size_t k = 0; k < count; ++k) {
                const auto j = static_cast<std::size_t>(adjacency_[first + k].agent);
                changed = changed | (record_changed_in_[j] + 1 == steps_);
            }
            if (!changed) {
                unchanged_[i] = 1;
                if (geometry_ && agent.motion_kind() == isa::Motion::Springs) {
                    core::NeighbourEntry* table = agent.replace_neighbours(static_cast<int>(count));
                    for (std::size_t k = 0; k < count; ++k) {
                        place(k, table[k]);
                    }
                }
                continue;
            }
        }
#endif
        // Entry k of the table (and its record) as adjacency k of agent i.
        auto fill = [&](auto& n, std::uint8_t* record, std::size_t k) {
            const Adjacent& adjacent = adjacency_[first + k];
            const auto e = static_cast<std::size_t>(adjacent.edge);
            n.id = static_cast<core::AgentId>(adjacent.agent);
            if (geometry_) {
                place(k, n);
            } else { // nothing reads them; over capacity, the nearest are kept all the same
                n.angle = 0;
                n.distance = over ? edge_geometry(e).distance : 0;
            }
            core::copy_record(record,
                              reinterpret_cast<const std::uint8_t*>(
                                  records_.data() + static_cast<std::size_t>(adjacent.agent) *
                                                        static_cast<std::size_t>(record_words_)),
                              record_bytes);
        };
        if (!over) { // written in place
            core::NeighbourEntry* table = agent.replace_neighbours(static_cast<int>(count));
            std::uint8_t* records = agent.replace_record(0); // then 8 * record_words_ each
            for (std::size_t k = 0; k < count; ++k) {
                fill(table[k], records + 8 * static_cast<std::size_t>(record_words_) * k, k);
            }
            continue;
        }
        // Over capacity: the nearest, sorted here first.
        nearest.resize(count);
        for (std::size_t k = 0; k < count; ++k) {
            fill(nearest[k], nearest[k].record, k);
        }
        std::stable_sort(nearest.begin(), nearest.end(),
                         [](const auto& a, const auto& b) { return a.distance < b.distance; });
        nearest.resize(core::CoreLimits::neighbours);
        std::sort(nearest.begin(), nearest.end(),
                  [](const auto& a, const auto& b) { return a.id < b.id; });
        agent.set_neighbours(nearest.data(), static_cast<int>(nearest.size()));
    }
}

geometry::Edge World::edge_geometry(std::size_t e) const {
    const auto a = static_cast<std::size_t>(edges_[e].first);
    const auto b = static_cast<std::size_t>(edges_[e].second);
    return geometry::edge(x_[b] - x_[a], y_[b] - y_[a]);
}

bool World::adjacent(int a, int b) const {
    auto begin = adjacency_.begin() + adjacency_start_[static_cast<std::size_t>(a)];
    auto end = adjacency_.begin() + adjacency_start_[static_cast<std::size_t>(a) + 1];
    return std::binary_search(
        begin, end, Adjacent{b, 0, false},
        [](const Adjacent& x, const Adjacent& y) { return x.agent < y.agent; });
}

void World::run_genomes() {
    workers_->run(agents_.size(), [this](int part, std::size_t begin, std::size_t end) {
        Part& mine = parts_[static_cast<std::size_t>(part)];
        mine.mail.clear();
        run_agents(begin, end, mine);
    });
    // The parts' mail in part order: in agent order, as one thread gathers it.
    mail_.swap(parts_[0].mail);
    for (std::size_t p = 1; p < parts_.size(); ++p) {
        mail_.insert(mail_.end(), parts_[p].mail.begin(), parts_[p].mail.end());
    }
}

// Agents begin .. end - 1 of the genome stage, their outboxes appended to the part's mail in
// order, then their springs' pulls turned into motion commands side by side.
void World::run_agents(std::size_t begin, std::size_t end, Part& part) {
    std::vector<core::Message>& mail = part.mail;
    // A few agents ahead, their memory is asked for while this one runs (thousands of agents
    // do not fit in the cache; the order of the steps is unchanged).
    constexpr std::size_t ahead = 3;
    for (std::size_t i = begin; i < end; ++i) {
        core::Agent& agent = agents_[i];
#if DEVO_STEP_MEMO
        if (i + ahead < end) {
            if (unchanged_[i + ahead] != 0) {
                agents_[i + ahead].prefetch_replay();
            } else {
                agents_[i + ahead].prefetch_step();
            }
        }
        if (unchanged_[i] != 0) {
            // The same step as the last: its record, links and (empty) outbox are as they were.
            agent.replay_unchanged();
            ++part.unchanged_steps;
            commands_[i].motion = agent.motion_kind();
            pulls_[i] = agent.spring_pull();
            continue;
        }
#else
        if (i + ahead < end) {
            agents_[i + ahead].prefetch_step();
        }
#endif
        agent.step();
        // What the world needs of the step, taken while the agent is in the cache: its motion
        // command, its record, and its outbox (in agent order, so the mail is sorted by sender).
        commands_[i].motion = agent.motion_kind();
        pulls_[i] = agent.spring_pull();
        keep_record(i);
        if (config_.linked_always) {
            keep_links(i);
        }
        for (int m = 0; m < agent.outbox_size(); ++m) {
            mail.push_back(agent.outbox(m));
        }
    }
    part.toward.resize(end - begin);
    fixed::to_polar_each(pulls_.data() + begin, part.toward.data(), static_cast<int>(end - begin));
    for (std::size_t i = begin; i < end; ++i) {
        commands_[i].turn = part.toward[i - begin].angle;
        commands_[i].distance = part.toward[i - begin].length;
    }
}

namespace {

// The eight side sensors, as on the PsiSwarm (docs/psiswarm.md): sensor k faces 22.5 + 45 k
// degrees clockwise from the heading, and sees within 22.5 degrees of that. Its direction and
// the two edges of its cone, as (along the heading, to the left) in the robot's frame.
constexpr double cos_eighth = 0.92387953251128674; // cos 22.5 degrees
constexpr double sin_eighth = 0.38268343236508977;
constexpr double half_sqrt2 = 0.70710678118654752;
struct Direction {
    double along, left;
};
constexpr Direction sensor_axis[8] = {{cos_eighth, -sin_eighth},  {sin_eighth, -cos_eighth},
                                      {-sin_eighth, -cos_eighth}, {-cos_eighth, -sin_eighth},
                                      {-cos_eighth, sin_eighth},  {-sin_eighth, cos_eighth},
                                      {sin_eighth, cos_eighth},   {cos_eighth, sin_eighth}};
// Edge m is 45 m degrees clockwise from the heading; sensor k's cone lies between edges k, k + 1.
constexpr Direction cone_edge[9] = {
    {1, 0},  {half_sqrt2, -half_sqrt2}, {0, -1}, {-half_sqrt2, -half_sqrt2},
    {-1, 0}, {-half_sqrt2, half_sqrt2}, {0, 1},  {half_sqrt2, half_sqrt2},
    {1, 0}};

} // namespace

// Which of the eight side sensors (bit k: sensor k) see a robot or a wall, for robot i heading
// along the unit vector (c, s). A sensor sees a body if part of it lies in the sensor's cone
// and its nearest point is within `sensor_reach_` of this robot's centre: a body at distance d
// spans asin(r / d) either side of its bearing, and overlaps a cone of half-width a about the
// axis u when the angle between them is at most a + asin(r / d), that is when its projection
// on u is at least cos(a) sqrt(d^2 - r^2) - sin(a) r. A sensor sees a wall if the farthest
// point of its cone within reach is beyond it. `bodies` calls its argument with each robot
// that may be near. Only the sensors in `Sensors` (a mask) are computed; the others read 0.
template <unsigned Sensors, typename Bodies, typename Position>
unsigned World::proximity_sensors(int i, double c, double s, Bodies&& bodies,
                                  Position&& position) const {
    const auto idx = static_cast<std::size_t>(i);
    const double radius = config_.robot.radius;
    const double reach = sensor_reach_;
    const double seen_within = (reach + radius) * (reach + radius);
    unsigned seen = 0; // branch-free: which robot is where is data
    bodies([&](int j) {
        const geometry::Point at = position(static_cast<std::size_t>(j));
        const double dx = at.x - x_[idx];
        const double dy = at.y - y_[idx];
        const double d2 = dx * dx + dy * dy;
        const double p = dx * c + dy * s;  // along the heading
        const double q = -dx * s + dy * c; // across it, to the left
        // (A body nearer than its own radius, which collisions never leave, counts as at d = r.)
        const double rim =
            cos_eighth * std::sqrt(std::max(d2 - radius * radius, 0.0)) - sin_eighth * radius;
        unsigned sensors = 0;
#pragma GCC unroll 8
        for (int k = 0; k < 8; ++k) {
            if ((Sensors >> k & 1) == 0) {
                continue; // unrolled: a constant test, no code
            }
            const double along = p * sensor_axis[k].along + q * sensor_axis[k].left;
            sensors |= static_cast<unsigned>(along >= rim) << k;
        }
        seen |= static_cast<unsigned>(d2 <= seen_within) * sensors;
    });
    // Walls: only within reach of one.
    const double half_w = config_.arena_width / 2;
    const double half_h = config_.arena_height / 2;
    const double room[4] = {half_w - x_[idx], half_w + x_[idx], half_h - y_[idx], half_h + y_[idx]};
    if (std::min({room[0], room[1], room[2], room[3]}) >= reach) {
        return seen;
    }
    // A direction (along, left) in the world: its x and y.
    auto world_x = [&](const Direction& d) { return d.along * c - d.left * s; };
    auto world_y = [&](const Direction& d) { return d.along * s + d.left * c; };
    for (int k = 0; k < 8; ++k) {
        if ((Sensors >> k & 1) == 0) {
            continue;
        }
        const Direction& a = sensor_axis[k];
        const Direction& e1 = cone_edge[k];
        const Direction& e2 = cone_edge[k + 1];
        // The cone's farthest extent toward each wall's outward normal (+x, -x, +y, -y): the
        // whole reach if the normal lies within the cone, else its nearer edge's.
        const double ax = world_x(a), ay = world_y(a);
        const double x1 = world_x(e1), y1 = world_y(e1), x2 = world_x(e2), y2 = world_y(e2);
        const double extent[4] = {
            ax >= cos_eighth ? 1 : std::max(x1, x2), -ax >= cos_eighth ? 1 : std::max(-x1, -x2),
            ay >= cos_eighth ? 1 : std::max(y1, y2), -ay >= cos_eighth ? 1 : std::max(-y1, -y2)};
        for (int w = 0; w < 4; ++w) {
            seen |= static_cast<unsigned>(reach * extent[w] > room[w]) << k;
        }
    }
    return seen;
}

unsigned World::proximity(int i) const {
    const auto idx = static_cast<std::size_t>(i);
    return proximity_sensors<0xFFu>(
        i, cos_[idx], sin_[idx],
        [&](auto&& visit) {
            for (int j = 0; j < size(); ++j) {
                if (j != i) {
                    visit(j);
                }
            }
        },
        [&](std::size_t j) {
            return geometry::Point{x_[j], y_[j]};
        });
}

// Turns robot idx by `angle` (radians, at most a step's turn): its heading, and the heading's
// unit vector by a rotation, brought back to unit length (one Newton step, so that rounding
// does not accumulate over a run).
void World::rotate_heading(std::size_t idx, double angle) {
    heading_[idx] = wrap(heading_[idx] + angle);
    const geometry::SineCosine r = geometry::turn_sin_cos(angle);
    const double c = cos_[idx] * r.cos - sin_[idx] * r.sin;
    const double s = sin_[idx] * r.cos + cos_[idx] * r.sin;
    const double unit = 1.5 - 0.5 * (c * c + s * s);
    cos_[idx] = c * unit;
    sin_[idx] = s * unit;
}

// Turns toward the commanded direction, then drives, within the robot's limits for one step.
void World::move(int i) {
    const auto idx = static_cast<std::size_t>(i);
    const core::MotionCommand& command = commands_[idx];
    const RobotModel& r = config_.robot;
    double max_turn = r.turn_rate * r.step_seconds;
    double max_drive = r.speed * r.step_seconds;
    double turn = 0;
    double drive = 0;
    switch (command.motion) {
    case isa::Motion::Springs:
        turn = from_bau(command.turn);
        drive = command.distance / 1000.0;
        break;
    case isa::Motion::Search: { // toward the flock's centre of mass (the tracker's direction)
        double cx = centre_x_, cy = centre_y_;
        turn = wrap(fast_atan2(cy - y_[idx], cx - x_[idx]) - heading_[idx]);
        drive = std::hypot(cx - x_[idx], cy - y_[idx]) > r.radius * 4 ? max_drive : 0;
        break;
    }
    case isa::Motion::RandomWalk: {
        std::uint32_t draw = next_random(random_[idx]);
        turn = (static_cast<double>(draw % 2001) / 1000.0 - 1.0) * max_turn;
        drive = max_drive;
        break;
    }
    case isa::Motion::Explore:
        // Thesis 5.1 (alpha): on a close obstacle ahead turn left, and keep it on the right-side
        // sensors: with nothing on the right, curve gently right to find it again (a tight curve
        // circles on the spot out of everything's reach). Around a flock this circles it
        // clockwise, passing every open port on its edge.
        {
            // The front pair (sensors 7 and 0) and the right side (sensors 1 and 2), the only
            // ones computed.
            // The robots before this one in id order have moved this step, the others not yet
            // (physics): the first where they are now, the others where they were.
            const unsigned seen = proximity_sensors<0x87u>(
                i, cos_[idx], sin_[idx],
                [&](auto&& visit) { bodies_.around(idx, sensed_cells_, visit); },
                [&](std::size_t j) {
                    return j < idx ? geometry::Point{x_[j], y_[j]}
                                   : geometry::Point{before_x_[j], before_y_[j]};
                });
            if ((seen & 0x81u) != 0) {
                turn = max_turn;
            } else if ((seen & 0x06u) != 0) {
                drive = max_drive;
            } else {
                turn = -max_turn / 8;
                drive = max_drive;
            }
            break;
        }
    case isa::Motion::Halt:
        break;
    }
    turn = std::clamp(wrap(turn), -max_turn, max_turn);
    if (turn != 0) {
        rotate_heading(idx, turn);
    }
    // Drive only once facing the target direction (within the step's turn), as the thesis's
    // robots turn first, then drive.
    bool facing = command.motion != isa::Motion::Springs ||
                  std::abs(wrap(from_bau(command.turn))) <= max_turn;
    drive = facing ? std::clamp(drive, 0.0, max_drive) : 0;
    if (drive > 0) {
        x_[idx] += drive * cos_[idx];
        y_[idx] += drive * sin_[idx];
    }
}

// No overlap: every overlapping pair is pushed apart along its axis, in relaxation rounds over
// the pairs near enough to touch, and robots stay inside the walls. After the first round only
// pairs with an end that moved since are looked at again. The first round pushes each pair
// just apart; the later ones, which only crowds and walls need, push `over_relaxation` times
// as far (successive over-relaxation: in a jam a round pushed just apart only halves what is
// left). The rounds end when no pair overlaps by more than `slack` of the diameter, or after
// `most_rounds` in a crowd still settling: the next step goes on from there.
void World::resolve_collisions() {
    constexpr int most_rounds = 16;
    constexpr double slack = 1e-4;
    constexpr double over_relaxation = 1.8;
    const double diameter = config_.robot.radius * 2;
    const double overlap = (diameter * (1 - slack)) * (diameter * (1 - slack));
    const double half_w = config_.arena_width / 2 - config_.robot.radius;
    const double half_h = config_.arena_height / 2 - config_.robot.radius;
    auto inside = [&](std::size_t i) {
        x_[i] = std::clamp(x_[i], -half_w, half_w);
        y_[i] = std::clamp(y_[i], -half_h, half_h);
    };
    for (std::size_t i = 0; i < x_.size(); ++i) {
        inside(i);
    }
    pushed_in_.assign(x_.size(), 0); // the last round that pushed each robot
    for (int round = 1; round <= most_rounds; ++round) {
        bool pushed = false;
        for (auto [a, b] : contacts_) {
            auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
            if (round > 1 && pushed_in_[ia] < round - 1 && pushed_in_[ib] < round - 1) {
                continue; // neither moved since this pair was last found apart
            }
            double dx = x_[ib] - x_[ia];
            double dy = y_[ib] - y_[ia];
            double d2 = dx * dx + dy * dy;
            if (d2 >= overlap) {
                continue;
            }
            double d = std::sqrt(d2);
            double ux = d > 1e-12 ? dx / d : 1.0;
            double uy = d > 1e-12 ? dy / d : 0.0;
            double push = (round == 1 ? 1.0 : over_relaxation) * (diameter - d) / 2;
            x_[ia] -= ux * push;
            y_[ia] -= uy * push;
            x_[ib] += ux * push;
            y_[ib] += uy * push;
            inside(ia);
            inside(ib);
            pushed_in_[ia] = pushed_in_[ib] = round;
            pushed = true;
        }
        if (!pushed) {
            break;
        }
    }
}

void World::physics() {
    // The centre of mass as the step began: every searching robot heads for the same point.
    double cx = 0, cy = 0;
    for (std::size_t j = 0; j < x_.size(); ++j) {
        cx += x_[j];
        cy += y_[j];
    }
    centre_x_ = x_.empty() ? 0 : cx / static_cast<double>(x_.size());
    centre_y_ = y_.empty() ? 0 : cy / static_cast<double>(y_.size());
    // The bodies near each robot this step, whatever the neighbourhood model and however long
    // ago it was refreshed: a camera's slow refresh changes what the robots are told, not what
    // they bump into. Cells as wide as the sensors reach when some robot explores (one cell
    // around it holds all it may sense), else as wide as two robots that may touch.
    const bool exploring =
        std::any_of(commands_.begin(), commands_.end(),
                    [](const core::MotionCommand& c) { return c.motion == isa::Motion::Explore; });
    bodies_.build(x_, y_, exploring ? std::max(touch_range_, sensed_range_) : touch_range_);
    bodies_.pairs_within(touch_range_, contacts_);
    const double seen = sensed_range_ / bodies_.cell();
    sensed_cells_ = static_cast<std::size_t>(std::ceil(seen));
    // The robots move in id order, and only an explorer's move reads the others (its sensors):
    // the robots on the springs move first, several at a time (drive_springs), then those that
    // search or walk at random, then the explorers in id order, each sensing those before it
    // where they moved to and the others where they were. The same moves as one by one in id
    // order.
    if (exploring) {
        before_x_ = x_;
        before_y_ = y_;
    }
    drive_springs();
    explorers_.resize(x_.size());
    std::size_t explorers = 0;
    for (int i = 0; i < size(); ++i) {
        const isa::Motion motion = commands_[static_cast<std::size_t>(i)].motion;
        if (motion == isa::Motion::Search || motion == isa::Motion::RandomWalk) {
            move(i);
        }
        explorers_[explorers] = i; // without a branch: which robot explores is data
        explorers += motion == isa::Motion::Explore;
    }
    for (std::size_t e = 0; e < explorers; ++e) {
        move(explorers_[e]);
    }
    resolve_collisions();
}

// move() of every robot on the springs, geometry::lanes at a time: per lane the very operations
// of move and rotate_heading, a selection for each branch, so every bit is theirs. A group with
// a lane off their common path (a turn beyond turn_sin_cos's series, a heading to wrap from
// further than a turn) takes move lane by lane.
void World::drive_springs() {
    using geometry::Doubles;
    using geometry::Masks;
    using geometry::splat;
    const RobotModel& r = config_.robot;
    const double max_turn = r.turn_rate * r.step_seconds;
    const double max_drive = r.speed * r.step_seconds;
    constexpr auto lanes = static_cast<std::size_t>(geometry::lanes);
    const std::size_t count = x_.size();
    std::size_t i = 0;
    auto load = [](const std::vector<double>& v, std::size_t at) {
        Doubles d;
        std::memcpy(&d, v.data() + at, sizeof d);
        return d;
    };
    auto store = [](std::vector<double>& v, std::size_t at, Doubles d) {
        std::memcpy(v.data() + at, &d, sizeof d);
    };
    for (; i + lanes <= count && max_turn <= 0.5; i += lanes) {
        const Masks springs = geometry::build<Masks>([&](std::size_t k) {
            return commands_[i + k].motion == isa::Motion::Springs ? -1 : 0;
        });
        if (!geometry::any(springs)) {
            continue;
        }
        const Doubles bau =
            geometry::build([&](std::size_t k) { return double(commands_[i + k].turn); });
        const Doubles thousandths =
            geometry::build([&](std::size_t k) { return double(commands_[i + k].distance); });
        const Doubles asked = bau / 65536.0 * geometry::two_pi; // from_bau
        const Doubles heading = load(heading_, i);
        const Doubles turn = asked < -max_turn
                                 ? splat(-max_turn)
                                 : (splat(max_turn) < asked ? splat(max_turn) : asked);
        const Doubles turned = heading + turn;
        // Off the common path: a turn to wrap (from_bau's are within a half turn), a turn beyond
        // the series (none within max_turn <= 0.5), or a heading to wrap by more than a turn.
        const Masks odd =
            springs & ((asked < -geometry::two_pi / 2) | (asked >= geometry::two_pi / 2) |
                       (geometry::absolute(turned) >= geometry::two_pi));
        if (geometry::any(odd)) {
            for (std::size_t k = 0; k < lanes; ++k) {
                if (springs[k] != 0) {
                    move(static_cast<int>(i + k));
                }
            }
            continue;
        }
        // rotate_heading, where the turn is not zero.
        const Masks rotates = springs & (turn != 0);
        const Doubles wrapped = turned >= geometry::two_pi / 2   ? turned - geometry::two_pi
                                : turned < -geometry::two_pi / 2 ? turned + geometry::two_pi
                                                                 : turned;
        const geometry::SinesCosines rotation = geometry::turn_sin_cos(turn);
        const Doubles c0 = load(cos_, i), s0 = load(sin_, i);
        const Doubles c = c0 * rotation.cos - s0 * rotation.sin;
        const Doubles s = s0 * rotation.cos + c0 * rotation.sin;
        const Doubles unit = 1.5 - 0.5 * (c * c + s * s);
        const Doubles cos_now = rotates ? c * unit : c0;
        const Doubles sin_now = rotates ? s * unit : s0;
        store(heading_, i, rotates ? wrapped : heading);
        store(cos_, i, cos_now);
        store(sin_, i, sin_now);
        // Drive only once facing the target direction (within the step's turn).
        const Masks facing = geometry::absolute(asked) <= max_turn;
        const Doubles asked_drive = thousandths / 1000.0;
        const Doubles clamped = asked_drive < 0                  ? splat(0)
                                : splat(max_drive) < asked_drive ? splat(max_drive)
                                                                 : asked_drive;
        const Doubles drive = facing ? clamped : splat(0);
        const Masks drives = springs & (drive > 0);
        const Doubles x = load(x_, i), y = load(y_, i);
        store(x_, i, drives ? x + drive * cos_now : x);
        store(y_, i, drives ? y + drive * sin_now : y);
    }
    for (; i < count; ++i) {
        if (commands_[i].motion == isa::Motion::Springs) {
            move(static_cast<int>(i));
        }
    }
}

void World::step() {
    using Clock = std::chrono::steady_clock;
    auto timed = [&](Stage stage, auto&& run) {
        if (!profiling_) {
            run();
            return;
        }
        auto start = Clock::now();
        run();
        stage_ns_[static_cast<int>(stage)] += static_cast<std::uint64_t>(
            std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count());
    };
    refreshed_ = config_.refresh_period > 0 &&
                 steps_ % static_cast<std::uint64_t>(config_.refresh_period) == 0;
    if (refreshed_) {
        timed(Stage::Neighbourhood, [&] { refresh_neighbourhood(); });
    }
    timed(Stage::Sense, [&] { sense(); });
    timed(Stage::Genome, [&] { run_genomes(); });
    timed(Stage::Physics, [&] { physics(); });
    ++steps_;
}

std::uint64_t World::hash() const {
    core::Fnv1a64 h;
    auto mix = [&](std::uint64_t v) { h.add_little_endian(v, 8); };
    for (std::size_t i = 0; i < agents_.size(); ++i) {
        // Positions to a micrometre: the hash does not depend on the last bits of a double.
        mix(static_cast<std::uint64_t>(std::llround(x_[i] * 1e6)));
        mix(static_cast<std::uint64_t>(std::llround(y_[i] * 1e6)));
        mix(static_cast<std::uint64_t>(std::llround(heading_[i] * 1e6)));
        for (int s = 0; s < program_.slot_count; ++s) {
            mix(static_cast<std::uint32_t>(agents_[i].slot(s)));
        }
        mix(static_cast<std::uint64_t>(agents_[i].link_count()));
    }
    return h.value();
}

} // namespace devo::sim
