#include "basic.hpp"

PNEUMA_PLUGIN("basic", "1.0.0") {
  pneuma::basic::register_math(registry);
  pneuma::basic::register_sources(registry);
  pneuma::basic::register_dynamic(registry);
}
