// The host simulator: N agent cores as disc robots in an arena. Hot data in flat arrays;
// the step is a fixed list of named stages; a run is deterministic for its seed.
#pragma once

#include "runtime/core/agent.h"
#include "runtime/sim/geometry.h"
#include "runtime/sim/grid.h"
#include "runtime/sim/neighbourhood.h"
#include "runtime/sim/robot_model.h"
#include "runtime/sim/workers.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace devo::sim {

struct WorldConfig {
    RobotModel robot{};
    double arena_width = 16; // the arena is centred on the origin
    double arena_height = 16;
    NeighbourhoodModel neighbourhood = NeighbourhoodModel::TrimmedDelaunay;
    double cutoff = 1.0;    // neighbours further than this are not neighbours
    int refresh_period = 1; // steps between neighbourhood recomputations
    // Whether two linked robots are each other's neighbours wherever they are (the station
    // that brokers the links tells each where the other is), or only while the neighbourhood
    // graph joins them (they resume when they meet again).
    bool linked_always = true;
    std::uint32_t seed = 1;
    std::vector<std::int32_t> params; // empty: the genome's defaults
    // Threads of the stages whose agents are independent (sense, genome): a run is the same
    // on any number of them.
    int threads = 1;
};

struct AgentSetup {
    std::uint8_t role;
    double x;
    double y;
    double heading; // radians
};

// The named stages of one step, in order; timed when profiling is on.
enum class Stage { Neighbourhood, Sense, Genome, Physics, Count };
const char* stage_name(Stage stage);

class World {
  public:
    World(const core::Program& program, const core::GenomeCode& code, WorldConfig config,
          const std::vector<AgentSetup>& agents);

    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    void step();
    void set_phase(std::uint8_t phase);
    void set_profiling(bool on) { profiling_ = on; }

    int size() const { return static_cast<int>(agents_.size()); }
    std::uint64_t steps() const { return steps_; }
    double x(int i) const { return x_[static_cast<std::size_t>(i)]; }
    double y(int i) const { return y_[static_cast<std::size_t>(i)]; }
    double heading(int i) const { return heading_[static_cast<std::size_t>(i)]; }
    const core::Agent& agent(int i) const { return agents_[static_cast<std::size_t>(i)]; }
    int role(int i) const { return roles_[static_cast<std::size_t>(i)]; } // as placed
    const std::vector<std::pair<int, int>>& edges() const { return edges_; }
    // Agent steps so far replayed as known unchanged (no refresh, no neighbour's record changed,
    // no mail), without comparing their inputs: a part of the agents' replayed_steps().
    std::uint64_t unchanged_steps() const;
    // Nanoseconds spent in each stage so far (profiling on).
    const std::array<std::uint64_t, static_cast<int>(Stage::Count)>& stage_nanoseconds() const {
        return stage_ns_;
    }

    // What robot i's eight side proximity sensors see now, robots and walls: bit k for sensor
    // k, which faces 22.5 + 45 k degrees clockwise from the heading (the PsiSwarm's layout,
    // docs/psiswarm.md) and covers 22.5 degrees either side of it, out to the robot model's
    // sensor range beyond the body. `explore` reads the front pair (7, 0) and the right side
    // (1, 2).
    unsigned proximity(int i) const;

    // A hash of every position, heading and agent slot: equal runs give equal hashes.
    std::uint64_t hash() const;

  private:
    void refresh_neighbourhood();
    void sense();
    void run_genomes();
    void sense_agents(int part, std::size_t begin, std::size_t end);
    void edge_geometries(std::size_t begin, std::size_t end);
    struct Part;
    void run_agents(std::size_t begin, std::size_t end, Part& part);
    void physics();
    void move(int i);
    void drive_springs();
    void resolve_collisions();
    template <unsigned Sensors, typename Bodies, typename Position>
    unsigned proximity_sensors(int i, double c, double s, Bodies&& bodies,
                               Position&& position) const;

    const core::Program& program_;
    WorldConfig config_;
    std::vector<core::Agent> agents_;
    std::vector<std::uint8_t> roles_;
    // Hot per-agent data, indexed by agent id.
    std::vector<double> x_, y_, heading_;
    // The unit vector of each heading, turned with it (no sine or cosine of the heading itself
    // on the step path).
    std::vector<double> cos_, sin_;
    void rotate_heading(std::size_t idx, double angle);
    std::vector<std::uint32_t> random_;      // per-agent generator for motion primitives
    double centre_x_ = 0, centre_y_ = 0;     // the flock's centre of mass this step
    std::vector<std::pair<int, int>> edges_; // the current neighbourhood, i < j, sorted
    DelaunayState delaunay_state_;
    struct Adjacent {
        int agent;
        int edge;      // index into edges_
        bool reversed; // this agent is the edge's second end
    };
    bool adjacent(int a, int b) const;
    // Each agent's neighbours, in id order: adjacency_[adjacency_start_[i] .. [i + 1]).
    std::vector<int> adjacency_start_;
    std::vector<Adjacent> adjacency_;
    std::vector<int> scratch_fill_;
    // The robots as the physics of this step begins, in cells: the pairs near enough to touch
    // (i < j, in the grid's order), and for the proximity sensors the robots around each one. Found
    // anew every step, whatever the neighbourhood model and its refresh.
    UniformGrid bodies_;
    double touch_range_ = 0;       // two robots that may touch after both drove
    double sensed_range_ = 0;      // a robot that a proximity sensor may see, centre to centre
    double sensor_reach_ = 0;      // from the centre to the nearest point of a body seen
    std::size_t sensed_cells_ = 0; // cells around a robot that hold every robot it may sense
    std::vector<std::pair<int, int>> contacts_;
    // The positions as the physics of this step began, for the explorers' sensors (physics), and
    // the explorers in id order.
    std::vector<double> before_x_, before_y_;
    std::vector<int> explorers_;
    std::vector<int> pushed_in_; // per robot, scratch of resolve_collisions
    // Per edge, this step: direction from its first end (bau, world frame) and length.
    std::vector<std::int32_t> edge_angle_;
    std::vector<std::int32_t> edge_distance_;
    bool geometry_ = true; // whether the program reads any (core::needs_neighbour_geometry)
    geometry::Edge edge_geometry(std::size_t e) const;
    std::vector<core::Message> mail_;           // last step's outboxes, by sender
    std::vector<core::MotionCommand> commands_; // last step's motion commands, by agent
    std::vector<fixed::Vector> pulls_;          // their springs' pulls (Agent::spring_pull)
    // Each part of a stage (Workers::parts(), run by one thread at a time): its scratch, the
    // outboxes its agents sent (run_genomes joins them in part order) and its count of
    // unchanged steps.
    struct Part {
        std::vector<core::Neighbour> table;
        std::vector<core::Message> mail;
        std::vector<fixed::Polar> toward; // the pulls as turns and distances
        std::uint64_t unchanged_steps = 0;
    };
    std::vector<Part> parts_;
    std::unique_ptr<Workers> workers_;
    // Each agent's last broadcast record, packed (record_words_ words each), taken as it steps:
    // the sense stage reads its neighbours' records here, in one small array, rather than
    // from each neighbour's agent, which thousands of agents spread over megabytes.
    std::vector<std::uint64_t> records_;
    int record_words_ = 0;
    void keep_record(std::size_t i);
    // The step in which each agent's record last changed (records_ was different before it).
    std::vector<std::uint64_t> record_changed_in_;
    // Agents whose inputs this step are those of their last step, which was at rest: no
    // refresh, the same neighbours (within capacity) with the same records, no mail. Their
    // tables are left as they are, but for distances and bearings where the springs need them,
    // and their steps replayed (core::Agent::replay_unchanged) without comparing the inputs.
    // Only for a genome that reads no distance or bearing (its geometry is then no input).
    std::vector<std::uint8_t> unchanged_;
    bool replays_unchanged_ = false;
    bool refreshed_ = false; // the neighbourhood was refreshed this step
    // Each agent's links to agents with higher ids, as its last step left them: links_above_[i *
    // CoreLimits::links ..], links_above_count_[i] of them (with config_.linked_always).
    std::vector<int> links_above_;
    std::vector<std::uint8_t> links_above_count_;
    void keep_links(std::size_t i);
    std::vector<std::pair<int, int>> extra_edges_, merged_edges_; // scratch
    std::uint64_t steps_ = 0;
    bool profiling_ = false;
    std::array<std::uint64_t, static_cast<int>(Stage::Count)> stage_ns_{};
};

} // namespace devo::sim
