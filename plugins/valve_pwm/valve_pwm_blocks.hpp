#pragma once

#include "pneuma/block.hpp"
#include "pneuma/plugin.hpp"

namespace pneuma::valve_pwm {

void register_pwm(Registry& r);
void register_antagonist(Registry& r);
void register_modes(Registry& r);

}  // namespace pneuma::valve_pwm
