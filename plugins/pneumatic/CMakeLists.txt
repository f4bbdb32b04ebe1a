# pneumatic: the cascade inner loop of the wrist — per-muscle pressure regulators on the
# on/off valves and an angle controller that turns θ_r into the four pressure references
# through the inverse static muscle model (model/: pneuma/model/antagonist.hpp).
add_library(pneuma_pneumatic_model STATIC model/pressure_regulator.cpp model/angle_controller.cpp)
target_include_directories(pneuma_pneumatic_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pneuma_pneumatic_model PUBLIC pneuma_model)
pneuma_plugin_visibility(pneuma_pneumatic_model)

pneuma_add_plugin(pneumatic
  SOURCES plugin.cpp pressure_block.cpp angle_block.cpp differential_block.cpp
  LIBS pneuma_pneumatic_model)
