# Frequency responses against closed forms: a first-order lag, a lightly damped second
# order, a pure delay (simulated exactly by the zero-order hold), a loop broken at a summing
# point, noise, a nonlinear plant at two amplitudes, and the reports.
pneuma_add_test(test_freqresp
  SOURCES test_freqresp_graph.cpp test_fft_window.cpp test_excitation.cpp test_first_order.cpp test_second_order.cpp test_delay.cpp
          test_noise_averaging.cpp test_loop.cpp test_margins.cpp test_nonlinear.cpp test_report.cpp
  LIBS pneuma_analysis pneuma_freqresp pneuma_test_support nlohmann_json::nlohmann_json
  LABELS freqresp)
