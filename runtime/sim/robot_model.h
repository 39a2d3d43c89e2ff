// The robots the simulator can model: body, drive and sensors (one table for simulator and
// experiment files).
#pragma once

#include <string>
#include <vector>

namespace devo::sim {

// The robot's body and drive (simulated time in seconds, lengths in world units).
struct RobotModel {
    std::string name;
    double radius;       // body radius
    double speed;        // maximum drive speed, units per second
    double turn_rate;    // maximum turn rate, radians per second
    double sensor_range; // proximity sensors reach this far beyond the body
    double step_seconds; // simulated time of one step
};

// The thesis's simulation (diameter 0.5 MU) and the PsiSwarm (metres; psiswarm.md); null if
// there is no model of that name.
const RobotModel* find_robot_model(const std::string& name);
std::vector<std::string> robot_model_names();

} // namespace devo::sim
