// Block registration of the kinematics plugin.
#pragma once

#include "pneuma/plugin.hpp"

namespace pneuma::kinematics {
void register_forward(Registry& r);
void register_inverse(Registry& r);
}  // namespace pneuma::kinematics
