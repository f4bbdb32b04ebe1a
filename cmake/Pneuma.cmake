# pneuma_add_plugin(NAME SOURCES file... [LIBS target...])
# Builds build/plugins/pneuma_NAME.so: hidden visibility and -fno-gnu-unique so that the
# library can really be unloaded and a rebuilt copy reloaded (DESIGN.md §3). Block types
# of this library are named NAME.TYPE in graphs.
function(pneuma_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIR" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR ${PNEUMA_PLUGIN_DIR})
  endif()
  add_library(pneuma_${name} MODULE ${P_SOURCES})
  target_link_libraries(pneuma_${name} PRIVATE pneuma_api ${P_LIBS})
  target_compile_options(pneuma_${name} PRIVATE -fno-gnu-unique)
  target_compile_definitions(pneuma_${name} PRIVATE ${P_DEFINITIONS})
  target_link_options(pneuma_${name} PRIVATE -Wl,--no-undefined -Wl,-z,now)
  set_target_properties(pneuma_${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR})
  set_property(GLOBAL APPEND PROPERTY PNEUMA_PLUGINS pneuma_${name})
endfunction()

# pneuma_plugin_visibility(TARGET): the plugin rules (hidden visibility, -fno-gnu-unique)
# for a static library that is linked into a plugin, so that the plugin stays unloadable.
function(pneuma_plugin_visibility target)
  target_compile_options(${target} PRIVATE -fno-gnu-unique)
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endfunction()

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
