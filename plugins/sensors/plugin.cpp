// The sensors plugin: sensors.angle (13-bit angle sensor), sensors.ft (six-axis F/T) and
// sensors.pressure (the muscles' gauge pressure transducers).
#include "sensors_blocks.hpp"

PNEUMA_PLUGIN("sensors", "1.0.0") {
  pneuma::sensors::register_angle(registry);
  pneuma::sensors::register_ft(registry);
  pneuma::sensors::register_pressure(registry);
}
