# pneuma_api: the headers a plugin sees (block, ports, plugin export, random numbers).
add_library(pneuma_api INTERFACE)
target_include_directories(pneuma_api INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pneuma_api INTERFACE Boost::headers)

# pneuma_core: graph loading, validation, scheduling, plugins, logging, running.
add_library(pneuma_core STATIC
  src/diagnostics.cpp
  src/yaml_tree.cpp
  src/units.cpp
  src/graph_spec.cpp
  src/config_impl.cpp
  src/schedule.cpp
  src/graph_build.cpp
  src/graph.cpp
  src/plugin_loader.cpp
  src/logger.cpp
  src/runner.cpp
  src/realtime.cpp
  src/describe.cpp
)
target_include_directories(pneuma_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE src)
target_compile_definitions(pneuma_core PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(pneuma_core PUBLIC pneuma_api yaml-cpp Threads::Threads ${CMAKE_DL_LIBS})
