# safety: the supervisor that trips the valves to a safe state and latches.
add_library(pneuma_safety_model STATIC supervisor.cpp)
target_include_directories(pneuma_safety_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(pneuma_safety_model PRIVATE -fno-gnu-unique)
set_target_properties(pneuma_safety_model PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

pneuma_add_plugin(safety SOURCES supervisor_block.cpp LIBS pneuma_safety_model)
