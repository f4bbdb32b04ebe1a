#pragma once

#include "pneuma/block.hpp"
#include "pneuma/plugin.hpp"

namespace pneuma::sensors {

void register_angle(Registry& r);
void register_ft(Registry& r);
void register_pressure(Registry& r);

}  // namespace pneuma::sensors
