# safety: the supervisor that trips the valves to a safe state and latches.
add_library(pneuma_safety_model STATIC supervisor.cpp)
target_include_directories(pneuma_safety_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
pneuma_plugin_visibility(pneuma_safety_model)

pneuma_add_plugin(safety SOURCES supervisor_block.cpp LIBS pneuma_safety_model)
