// Block registration of the impedance plugin; each block file registers its own type.
#pragma once

#include "pneuma/plugin.hpp"

namespace pneuma::impedance {
void register_conventional(Registry& r);
void register_hammerstein(Registry& r);
void register_judger(Registry& r);
}  // namespace pneuma::impedance
