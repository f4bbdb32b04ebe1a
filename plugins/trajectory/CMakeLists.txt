# trajectory: reference joint angles (sine, square, step, ramp, smoothed square).
add_library(pneuma_trajectory_model STATIC shapes.cpp)
target_include_directories(pneuma_trajectory_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
pneuma_plugin_visibility(pneuma_trajectory_model)

pneuma_add_plugin(trajectory SOURCES joint_block.cpp LIBS pneuma_trajectory_model)

set_property(GLOBAL APPEND PROPERTY PNEUMA_BENCH_LIBS pneuma_trajectory_model)
