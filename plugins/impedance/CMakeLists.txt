# impedance: conventional (eq. 3–7) and Hammerstein adaptive (eq. 8–21) impedance
# controllers and the contact judger. pneuma_impedance_model is the control laws without the
# framework (unit tests and the benchmark link it); the model they control with (linear
# element, Hammerstein static map, Γ) is pneuma_model_hammerstein (model/), the copy that
# identification fits. The plugin wraps them in blocks.
add_library(pneuma_impedance_model STATIC
  lyapunov.cpp
  hammerstein_law.cpp
  adaptive_law.cpp
  conventional_impedance.cpp
  hammerstein_impedance.cpp)
target_include_directories(pneuma_impedance_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pneuma_impedance_model PUBLIC Eigen3::Eigen pneuma_model_hammerstein)
pneuma_plugin_visibility(pneuma_impedance_model)

pneuma_add_plugin(impedance
  SOURCES plugin.cpp conventional_block.cpp hammerstein_block.cpp judger_block.cpp
  LIBS pneuma_impedance_model)

set_property(GLOBAL APPEND PROPERTY PNEUMA_BENCH_LIBS pneuma_impedance_model)
