# sensors: the rig's angle sensor and six-axis force/torque sensor, simulated.
add_library(pneuma_sensors_model STATIC model/ft_sensor.cpp)
target_include_directories(pneuma_sensors_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pneuma_sensors_model PUBLIC pneuma_api)
pneuma_plugin_visibility(pneuma_sensors_model)

pneuma_add_plugin(sensors SOURCES plugin.cpp angle_block.cpp ft_block.cpp pressure_block.cpp LIBS pneuma_sensors_model)
