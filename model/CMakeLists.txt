# The domain model shared by the plant and the controllers' feedforward: pneumatic-muscle
# statics (Tondu–Lopez), eq. 22 geometry, ISO 6358 valve flow, chamber pressure.
# Header-only, no framework dependency.
add_library(pneuma_model INTERFACE)
target_include_directories(pneuma_model INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pneuma_model INTERFACE Eigen3::Eigen)
