// An experiment: the genome to grow, its parameters, the robots and their world, the overseer,
// the seeds, and the phenotype expected of every run. Loaded from a YAML file
// (docs/experiments.md); this interface holds plain data only, no YAML types.
#pragma once

#include "experiment/shape_tree.h"
#include "runtime/sim/neighbourhood.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace devo::experiment {

// Lengths are in world units (MU for the thesis robot); times are in simulation steps.

struct Point2 {
    double x = 0;
    double y = 0;
};

struct Interval {
    double min = 0;
    double max = 0;
};

// A genome parameter set by the experiment. Names and types are checked against the genome
// by the caller, so each carries where it was written.
struct ParamValue {
    std::string name;
    std::variant<std::int64_t, double, bool> value; // 7 -> int64_t, 7.0 -> double, true -> bool
    Location name_location;
    Location value_location;
};

// ---- Placement of a group of robots; the arena is centred on the origin.
struct UniformPlacement { // uniform in the rectangle x by y
    Interval x;
    Interval y;
};
struct CentralPlacement { // uniform in the disc (a "central area")
    Point2 center;
    double radius = 0;
};
struct PeripheryPlacement { // uniform in the ring inner <= r <= outer (its periphery)
    Point2 center;
    double inner = 0;
    double outer = 0;
};
struct GridPlacement { // row by row from origin, +x first, then +y
    Point2 origin;
    double spacing = 0;
    std::int64_t columns = 0;
};
struct FixedPlacement { // exactly these positions, one per robot
    std::vector<Point2> points;
    std::vector<Location> locations; // of each point
};
using Placement = std::variant<UniformPlacement, CentralPlacement, PeripheryPlacement,
                               GridPlacement, FixedPlacement>;

struct RobotGroup {
    std::string role;
    std::int64_t count = 0;
    Placement place;
    Location role_location;
    Location place_location;
    Location location; // the group's entry in `robots`
};

// The robot's geometry preset (the simulator's robot model of the same name).
struct RobotGeometry {
    std::string preset = "thesis"; // thesis | psiswarm
    double diameter = 0.5;         // the preset's, unless the file overrides it
    Location location;
};

struct Arena {
    double width = 16;
    double height = 16;
};

struct NeighbourhoodSpec {
    sim::NeighbourhoodModel model = sim::NeighbourhoodModel::TrimmedDelaunay;
    double cutoff = 0;         // the loader's default: sim::default_cutoff_diameters diameters
    std::int64_t refresh = 1;  // steps between recomputations
    bool linked_always = true; // linked robots are neighbours at any distance ('linked: always')
};

// ---- The overseer: quiet timers that change the phase or end the run.
enum class OverseerEvent {
    GradientChanged, // an agent's value of a gradient changed
    SourceMoved,     // an agent became or stopped being a gradient's source
    LinkFormed,
    LinkBroken,
    Message, // a directed message was sent
};

struct QuietEvent {
    OverseerEvent event = OverseerEvent::GradientChanged;
    std::vector<std::string> names; // gradients or messages it is limited to; empty: any
    std::vector<Location> name_locations;
    std::optional<std::string> role; // only agents of this role count
    Location role_location;
    Location location;
};

// Fires after `after_quiet` consecutive steps without any of `quiet_on` (none: a plain timer
// counted from the start of the phase).
struct QuietTimer {
    std::int64_t after_quiet = 0;
    std::vector<QuietEvent> quiet_on;
    Location location;
};

struct PhaseChange {
    std::string phase; // the phase entered when the timer fires
    QuietTimer timer;  // counted from the previous phase change (or step 0)
    Location phase_location;
};

struct OverseerSpec {
    std::vector<PhaseChange> phases; // in order
    std::optional<QuietTimer> end;   // ends the run early; `steps` always ends it
};

// ---- Phenotype expectations
struct CountRange { // an exact count has min == max
    std::int64_t min = 0;
    std::int64_t max = 0;
    bool contains(std::int64_t n) const { return min <= n && n <= max; }
};

struct RoleCount {
    std::string role;
    CountRange range;
    Location location;
};

// Agents whose state (or any broadcast slot) `state` holds `value` (text as written: an enum
// member, true/false or a number; resolved against the genome by the caller).
struct StateCount {
    std::string state;
    std::string value;
    CountRange range;
    Location state_location;
    Location value_location;
};

struct CountExpectations {
    std::optional<CountRange> linked;   // agents with at least one link
    std::optional<CountRange> unlinked; // agents with none
    std::vector<RoleCount> roles;
    std::vector<StateCount> states;
    Location linked_location;
    Location unlinked_location;
};

// Legs of `length` agents (the chain agent they hang from not counted) over `port`, hanging
// from the chain agents at the 0-based positions `at` (the root is position 0).
struct Legs {
    std::string port;
    std::int64_t length = 0;
    std::vector<std::int64_t> at;
    Location port_location;
    Location location;
};

// The root starts a chain of `length` agents (root included); with `port`, over that port
// only. Legs hang from it; the structure holds nothing else.
struct ChainShape {
    std::int64_t length = 0;
    std::optional<std::string> port;
    Location port_location;
    std::vector<Legs> legs;
};

// A rooted, unordered tree; labels are only names for the reader.
struct TreeShape {
    TreeNode root;
    std::string text; // as written
};

// The link graph's component containing the one robot of `root_role`.
struct StructureExpectation {
    std::string root_role = "seed";
    Location root_location;
    std::variant<ChainShape, TreeShape> shape;
    Location location;
};

// Agents picked for shape checks: those of `role` (if given) whose states hold every value of
// `states` (text as written, resolved against the genome at binding).
struct AgentGroup {
    std::string name;
    std::optional<std::string> role;
    Location role_location;
    std::vector<StateCount> states; // `range` unused
    Location location;
};

// One check in space on groups of agents (docs/experiments.md, "shape", defines each measure).
struct ShapeCheck {
    enum class Measure {
        Size,       // the group's agent count in `count`
        Connected,  // one component of the neighbourhood graph
        Elongation, // principal-axis ratio in [at_least, at_most]
        Protrusion, // extent away from `other` over extent across, in [at_least, at_most]
        Touches,    // some agent of the group is a neighbour of one of `other`
        Angle,      // angle between the group and `other` seen from `from`: `angle` +- `tolerance`
    };
    Measure measure = Measure::Size;
    std::string group;
    std::string other; // Protrusion, Touches, Angle
    std::string from;  // Angle
    CountRange count;  // Size
    std::optional<double> at_least, at_most;
    double angle = 0, tolerance = 0; // degrees
    Location location;
};

struct Expectation {
    double share = 1.0;               // of `seeds` that must pass every check below
    std::vector<std::uint64_t> seeds; // the experiment's seeds unless the block gives its own
    std::optional<StructureExpectation> structure;
    CountExpectations counts;
    std::vector<AgentGroup> groups; // named groups for `shape`
    std::vector<ShapeCheck> shape;
    // Every link at most this long (world units): the structure holds together in space.
    std::optional<double> longest_link;
    Location longest_link_location;
    // The settle time is the first step from which every check holds to the end of the run.
    std::optional<std::int64_t> settled_by;    // the settle time is at most this
    std::optional<std::int64_t> settled_after; // the settle time is at least this
    Location settled_by_location;
    Location settled_after_location;
    Location location;

    // How many of `seeds` must pass: ceil(share * seeds).
    std::size_t required_passes() const;
};

struct Experiment {
    std::string name;
    std::string genome;      // as written
    std::string genome_path; // resolved against the experiment file's directory
    Location genome_location;
    std::vector<ParamValue> params;
    std::vector<RobotGroup> robots;
    RobotGeometry robot;
    Arena arena;
    NeighbourhoodSpec neighbourhood;
    OverseerSpec overseer;
    std::int64_t steps = 0;
    std::vector<std::uint64_t> seeds{1};
    std::vector<Expectation> expectations;

    std::int64_t robot_count() const;
    std::int64_t robots_of_role(const std::string& role) const;
};

// Parses and checks `source`; every problem is a diagnostic at its node. Returns the
// experiment when there are no errors (warnings allowed).
std::optional<Experiment> load_experiment(const SourceFile& source, Diagnostics& diagnostics);

struct ExperimentLoad {
    std::unique_ptr<SourceFile> source; // owned here: diagnostics point into it
    std::unique_ptr<Diagnostics> diagnostics;
    std::optional<Experiment> experiment;

    bool ok() const { return experiment.has_value(); }
};

// Reads and loads the experiment file at `path`; an unreadable file is a diagnostic.
ExperimentLoad load_experiment_file(const std::string& path);

// The tree a chain-with-legs shape describes (ports dropped), for comparing with link graphs.
TreeNode chain_tree(const ChainShape& chain);

} // namespace devo::experiment
