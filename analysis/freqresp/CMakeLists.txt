# pneuma_freqresp: frequency responses from logged signals, the maths only (no graph): the
# excitations (multisine, log chirp, stepped sine: one value per tick, no allocation),
# the estimators (H1 over Welch segments, periodic averaging, stepped-sine correlation;
# loop breaking at a summing point), the margins and bandwidth, and the reports (CSV, JSON
# summary, gnuplot Bode script). `pneuma freqresp` and the Python module run graphs with it.
add_library(pneuma_freqresp STATIC
  src/fft.cpp src/window.cpp src/frequency_response.cpp src/phase.cpp src/multisine.cpp src/log_chirp.cpp
  src/stepped_sine.cpp src/excitation.cpp src/excitation_checks.cpp src/line_spectra.cpp src/welch.cpp
  src/periodic.cpp src/sine_correlation.cpp src/loop_break.cpp src/margins.cpp src/report.cpp)
target_include_directories(pneuma_freqresp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(pneuma_freqresp PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
pneuma_plugin_visibility(pneuma_freqresp)  # linked into the excitation plugin too
