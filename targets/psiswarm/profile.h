// The PsiSwarm's target profile for the compiler's static bounds (compiler/bounds.h).
#pragma once

#include "compiler/bounds.h"

namespace devo::psiswarm {

// LPC1768 with the capacities of capacities.h, Bluetooth brokered by the tracking station.
const TargetProfile& profile();

} // namespace devo::psiswarm
