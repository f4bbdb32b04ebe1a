// The pneumatic plugin: the wrist's cascade inner loop. pneumatic.pressure (per-muscle
// pressure regulators: fill, hold, vent), pneumatic.angle (θ_r → the four pressure
// references: inverse static muscle model + PID) and pneumatic.differential (a signed
// command per axis, e.g. PSA-MFAC's u, → differential pressure references).
#include "blocks.hpp"

PNEUMA_PLUGIN("pneumatic", "1.0.0") {
  pneuma::pneumatic::register_pressure(registry);
  pneuma::pneumatic::register_angle(registry);
  pneuma::pneumatic::register_differential(registry);
}
