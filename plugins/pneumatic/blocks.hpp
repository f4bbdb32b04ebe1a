#pragma once

#include "pneuma/block.hpp"
#include "pneuma/plugin.hpp"

namespace pneuma::pneumatic {

void register_pressure(Registry& r);
void register_angle(Registry& r);
void register_differential(Registry& r);

}  // namespace pneuma::pneumatic
