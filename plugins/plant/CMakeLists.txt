# plant: the pneumatic-muscle wrist, the ideal position servo and their environments.
# pneuma_plant_model is the physics without the framework (unit tests and benchmarks
# link it); the plugin wraps it in blocks.
add_library(pneuma_plant_model STATIC
  model/environment.cpp
  model/step_check.cpp
  model/environment_presets.cpp
  model/servo.cpp
  model/wrist.cpp)
target_include_directories(pneuma_plant_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pneuma_plant_model PUBLIC Eigen3::Eigen pneuma_api pneuma_model)
pneuma_plugin_visibility(pneuma_plant_model)

pneuma_add_plugin(plant
  SOURCES plugin.cpp env_config.cpp wrist_block.cpp servo_block.cpp
  LIBS pneuma_plant_model)

set_property(GLOBAL APPEND PROPERTY PNEUMA_BENCH_LIBS pneuma_plant_model)
