// The blocks every graph needs. Each file registers its own types.
#pragma once

#include "pneuma/plugin.hpp"

namespace pneuma::basic {
void register_math(Registry& r);
void register_sources(Registry& r);
void register_dynamic(Registry& r);
}  // namespace pneuma::basic
