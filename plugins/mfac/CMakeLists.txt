# mfac: the PSA-MFAC inner position loop (eq. 23–25). pneuma_mfac_model is the law without
# the framework (unit tests and the benchmark link it).
add_library(pneuma_mfac_model STATIC psa_mfac.cpp)
target_include_directories(pneuma_mfac_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(pneuma_mfac_model PRIVATE -fno-gnu-unique)
set_target_properties(pneuma_mfac_model PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

pneuma_add_plugin(mfac SOURCES mfac_block.cpp LIBS pneuma_mfac_model)

set_property(GLOBAL APPEND PROPERTY PNEUMA_BENCH_LIBS pneuma_mfac_model)
