// The impedance plugin: conventional and Hammerstein adaptive impedance, contact judger.
#include "blocks.hpp"

PNEUMA_PLUGIN("impedance", "1.0.0") {
  pneuma::impedance::register_conventional(registry);
  pneuma::impedance::register_hammerstein(registry);
  pneuma::impedance::register_judger(registry);
}
