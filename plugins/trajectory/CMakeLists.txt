# trajectory: reference joint angles (sine, square, step, ramp, smoothed square).
add_library(pneuma_trajectory_model STATIC shapes.cpp)
target_include_directories(pneuma_trajectory_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(pneuma_trajectory_model PRIVATE -fno-gnu-unique)
set_target_properties(pneuma_trajectory_model PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

pneuma_add_plugin(trajectory SOURCES joint_block.cpp LIBS pneuma_trajectory_model)

set_property(GLOBAL APPEND PROPERTY PNEUMA_BENCH_LIBS pneuma_trajectory_model)
