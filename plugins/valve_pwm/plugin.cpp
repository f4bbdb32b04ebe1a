// The valve_pwm plugin: valve_pwm.pwm (duties → valve states) and valve_pwm.antagonist
// (signed axis commands → duties).
#include "valve_pwm_blocks.hpp"

PNEUMA_PLUGIN("valve_pwm", "1.0.0") {
  pneuma::valve_pwm::register_pwm(registry);
  pneuma::valve_pwm::register_antagonist(registry);
}
