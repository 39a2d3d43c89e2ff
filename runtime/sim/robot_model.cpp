// The robots the simulator can model.
#include "runtime/sim/robot_model.h"

namespace devo::sim {

namespace {

const RobotModel robot_models[] = {
    // Thesis simulation: 0.5 MU diameter; a step is 0.1 s; speed and turn rate as measured
    // on the PsiSwarm, scaled by body size (0.152 m/s for 0.108 m -> 0.7 MU/s for 0.5 MU).
    {"thesis", 0.25, 0.7, 2.97, 0.25, 0.1},
    // PsiSwarm (psiswarm.md): radius 0.054 m, 0.152 m/s at motor speed 0.6, about 170 deg/s,
    // side IR sensors reach about 0.05 m.
    {"psiswarm", 0.054, 0.152, 2.97, 0.05, 0.1},
};

} // namespace

const RobotModel* find_robot_model(const std::string& name) {
    for (const RobotModel& m : robot_models) {
        if (m.name == name) {
            return &m;
        }
    }
    return nullptr;
}

std::vector<std::string> robot_model_names() {
    std::vector<std::string> out;
    for (const RobotModel& m : robot_models) {
        out.push_back(m.name);
    }
    return out;
}

} // namespace devo::sim
