// The kinematics plugin: forward and inverse kinematics of the wrist, eq. (22).
#include "blocks.hpp"

PNEUMA_PLUGIN("kinematics", "1.0.0") {
  pneuma::kinematics::register_forward(registry);
  pneuma::kinematics::register_inverse(registry);
}
