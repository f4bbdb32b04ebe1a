# pneuma_add_plugin and pneuma_plugin_visibility: the file that find_package(pneuma) installs.
include(${CMAKE_CURRENT_LIST_DIR}/PneumaPlugin.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/PneumaGraphTest.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/PneumaDigest.cmake)

# pneuma_add_test(NAME SOURCES file... [LIBS target...] [LABELS label...] [SERIAL])
# A GoogleTest executable registered with ctest (one ctest entry per test case). SERIAL:
# its cases never run beside other tests (wall-clock tests on a shared 2-core machine).
function(pneuma_add_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS;LABELS" ${ARGN})
  set(serial OFF)
  if(T_SERIAL)
    set(serial ON)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${T_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  get_property(plugins GLOBAL PROPERTY PNEUMA_PLUGINS)
  if(plugins)
    add_dependencies(${name} ${plugins})
  endif()
  include(GoogleTest)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "PNEUMA_PLUGIN_PATH=${PNEUMA_PLUGIN_DIR}" RUN_SERIAL ${serial}
    DISCOVERY_TIMEOUT 60)
endfunction()


# pneuma_fuzzer(OUT): OUT is true when clang++ (PNEUMA_CLANGXX) builds a libFuzzer target
# with AddressSanitizer (Debian: clang, libclang-rt-14-dev); probed once per configure.
function(pneuma_fuzzer out)
  get_property(probed GLOBAL PROPERTY PNEUMA_FUZZER_PROBED)
  if(NOT probed)
    find_program(PNEUMA_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
    set(ok OFF)
    if(PNEUMA_CLANGXX)
      file(WRITE ${PROJECT_BINARY_DIR}/fuzz_probe.cpp
           "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
      execute_process(COMMAND ${PNEUMA_CLANGXX} -fsanitize=fuzzer,address ${PROJECT_BINARY_DIR}/fuzz_probe.cpp
                              -o ${PROJECT_BINARY_DIR}/fuzz_probe RESULT_VARIABLE probe OUTPUT_QUIET ERROR_QUIET)
      if(probe EQUAL 0)
        set(ok ON)
      endif()
    endif()
    set_property(GLOBAL PROPERTY PNEUMA_FUZZER_PROBED ON)
    set_property(GLOBAL PROPERTY PNEUMA_FUZZER_OK ${ok})
  endif()
  get_property(ok GLOBAL PROPERTY PNEUMA_FUZZER_OK)
  set(${out} ${ok} PARENT_SCOPE)
endfunction()

# pneuma_fuzz_skipped(NAME [WHY]): a fuzz test that reports itself skipped, saying why
# (by default: no clang with its fuzzer runtime).
function(pneuma_fuzz_skipped name)
  set(why "clang with -fsanitize=fuzzer not found (apt-get install clang libclang-rt-14-dev)")
  if(ARGC GREATER 1)
    set(why "${ARGV1}")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${why}")
  set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endfunction()

# ---- coverage-guided fuzzing of pneuma's own code (tests/fuzz, docs/fuzzing.md) ----
# With PNEUMA_FUZZ (the asan preset: clang, PNEUMA_SANITIZE), pneuma_fuzz_instrument()
# compiles every target that follows with -fsanitize=fuzzer-no-link, so that libFuzzer's
# coverage is of the parsers themselves (the core libraries, graphtest, the plugins), not
# only of the harness; a fuzz target then links libFuzzer (-fsanitize=fuzzer) into an
# ordinary executable that links those libraries. It needs clang with its fuzzer runtime
# (Debian: clang, libclang-rt-14-dev) and the sanitizers (whose runtime provides the
# coverage callbacks of every other executable and of the plugins); without them the
# fuzz tests report themselves skipped. The aggregate target pneuma_fuzz (tests/) builds
# every fuzz target (the README's test command builds it in the asan preset).
function(pneuma_fuzz_instrument)
  set(PNEUMA_FUZZ_ACTIVE OFF PARENT_SCOPE)
  set(PNEUMA_FUZZ_WHY "" PARENT_SCOPE)
  if(NOT PNEUMA_FUZZ)
    return()
  endif()
  set(why "")
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(why "PNEUMA_FUZZ needs clang (the asan preset), not ${CMAKE_CXX_COMPILER_ID}")
  elseif(NOT PNEUMA_SANITIZE)
    set(why "PNEUMA_FUZZ needs PNEUMA_SANITIZE (the asan preset)")
  else()
    set(probe_dir ${PROJECT_BINARY_DIR}/fuzz_instrument_probe)
    file(WRITE ${probe_dir}/probe.cpp
         "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -fsanitize=fuzzer,address,undefined ${probe_dir}/probe.cpp
                            -o ${probe_dir}/probe RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(NOT rc EQUAL 0)
      set(why "clang with -fsanitize=fuzzer not found (apt-get install clang libclang-rt-14-dev)")
    endif()
  endif()
  if(why)
    message(STATUS "pneuma: fuzz tests skipped: ${why}")
    set(PNEUMA_FUZZ_WHY "${why}" PARENT_SCOPE)
    return()
  endif()
  message(STATUS "pneuma: fuzzing on: every target with -fsanitize=fuzzer-no-link, fuzz targets with libFuzzer")
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(PNEUMA_FUZZ_ACTIVE ON PARENT_SCOPE)
endfunction()

# pneuma_add_fuzzer(NAME SOURCES file... [LIBS target...] [INCLUDES dir...] [DEFINITIONS def...]
#                   [LABELS label...] [SECONDS s] [MAX_LEN bytes])
# Fuzz target fuzz_NAME from its harness (LLVMFuzzerTestOneInput), its seed corpus
# tests/fuzz/corpus/NAME/ and its regression inputs tests/fuzz/regressions/NAME/ (every
# finding, kept as a file). One ctest test, fuzz_NAME, labelled fuzz:
#   PNEUMA_FUZZ on: the regression inputs once each, then SECONDS (20) of fuzzing from the
#     corpus (run_fuzzer.cmake: -timeout, -rss_limit_mb=512; new inputs and findings go to
#     the build tree, never to the source tree); RUN_SERIAL, as a fuzzer takes a core;
#   PNEUMA_FUZZ off: the harness with a main() of its own (replay_main.cpp) runs the corpus
#     and the regression inputs once, so that every build checks them;
#   PNEUMA_FUZZ asked for but not possible: the test reports itself skipped, saying why.
function(pneuma_add_fuzzer name)
  cmake_parse_arguments(F "" "SECONDS;MAX_LEN" "SOURCES;LIBS;INCLUDES;DEFINITIONS;LABELS" ${ARGN})
  if(NOT F_SECONDS)
    set(F_SECONDS 20)
  endif()
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 4096)
  endif()
  set(target fuzz_${name})
  set(labels fuzz ${F_LABELS})
  set(fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
  if(PNEUMA_FUZZ AND NOT PNEUMA_FUZZ_ACTIVE)
    pneuma_fuzz_skipped(${target} "${PNEUMA_FUZZ_WHY}")
    set_tests_properties(${target} PROPERTIES LABELS "${labels}")
    return()
  endif()
  set(sources ${F_SOURCES})
  if(NOT PNEUMA_FUZZ_ACTIVE)
    list(APPEND sources ${fuzz_dir}/replay_main.cpp)
  endif()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${F_LIBS} ${CMAKE_DL_LIBS})
  target_include_directories(${target} PRIVATE ${fuzz_dir} ${F_INCLUDES})
  target_compile_definitions(${target} PRIVATE ${F_DEFINITIONS})
  # not beside bin/: a fuzz target must not find the build's plugins by itself (the graph
  # harnesses give the loader the basic plugin alone)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/fuzz)
  add_dependencies(pneuma_fuzz ${target})
  set(corpus ${fuzz_dir}/corpus/${name})
  set(regressions ${fuzz_dir}/regressions/${name})
  if(PNEUMA_FUZZ_ACTIVE)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(work ${PROJECT_BINARY_DIR}/tests/fuzz/${name})
    add_test(NAME ${target}
             COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DNAME=${name} -DWORK=${work}
                     -DCORPUS=${corpus} -DREGRESSIONS=${regressions} -DSECONDS=${F_SECONDS} -DMAX_LEN=${F_MAX_LEN}
                     -P ${fuzz_dir}/run_fuzzer.cmake)
    math(EXPR timeout "${F_SECONDS} + 120")
    set_tests_properties(${target} PROPERTIES LABELS "${labels}" RUN_SERIAL TRUE TIMEOUT ${timeout})
  else()
    add_test(NAME ${target} COMMAND ${target} ${corpus} ${regressions})
    set_tests_properties(${target} PROPERTIES LABELS "${labels}" TIMEOUT 300)
  endif()
endfunction()
