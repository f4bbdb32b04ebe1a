// The rig plugin: rig.serial (Mega2560 over USB serial) and rig.ati_netft (Net F/T, UDP).
#include "pneuma/plugin.hpp"

namespace pneuma::rig {
void register_serial(Registry& r);
void register_netft(Registry& r);
}  // namespace pneuma::rig

PNEUMA_PLUGIN("rig", "1.0.0") {
  pneuma::rig::register_serial(registry);
  pneuma::rig::register_netft(registry);
}
