// The sensors plugin: sensors.angle (13-bit angle sensor) and sensors.ft (six-axis F/T).
#include "sensors_blocks.hpp"

PNEUMA_PLUGIN("sensors", "1.0.0") {
  pneuma::sensors::register_angle(registry);
  pneuma::sensors::register_ft(registry);
}
