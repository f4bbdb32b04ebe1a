# mfac: the PSA-MFAC inner position loop (eq. 23–25). pneuma_mfac_model is the law without
# the framework (unit tests and the benchmark link it).
add_library(pneuma_mfac_model STATIC psa_mfac.cpp)
target_include_directories(pneuma_mfac_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
pneuma_plugin_visibility(pneuma_mfac_model)

pneuma_add_plugin(mfac SOURCES mfac_block.cpp LIBS pneuma_mfac_model)

set_property(GLOBAL APPEND PROPERTY PNEUMA_BENCH_LIBS pneuma_mfac_model)
