# pneuma_analysis: what the tools that run graphs and measure them share (pneuma test,
# reproduce, sweep, the Python module, the tests' fixtures): a graph simulated into typed
# arrays (simulate.hpp), signal statistics, the run measures of a contact experiment and
# the metric expressions of a sweep, the one thread pool (parallel.hpp), the sweep engine
# (a grid of overrides, each point loaded, run and measured).
add_library(pneuma_analysis STATIC src/simulate.cpp src/signal_stats.cpp src/run_metrics.cpp src/metric.cpp src/sweep.cpp src/freqresp_graph.cpp
  src/gnuplot.cpp)
target_include_directories(pneuma_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pneuma_analysis PUBLIC pneuma_runtime pneuma_freqresp Threads::Threads)
add_subdirectory(freqresp)
