set(TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test_plugins)
pneuma_add_plugin(test SOURCES plugins/test_blocks.cpp OUTPUT_DIR ${TEST_PLUGIN_DIR})
pneuma_add_plugin(badabi SOURCES plugins/test_blocks.cpp OUTPUT_DIR ${TEST_PLUGIN_DIR}
  DEFINITIONS PNEUMA_ABI_VERSION=999u TEST_LIB_NAME="badabi")
add_library(pneuma_notaplugin MODULE plugins/not_a_plugin.cpp)
set_target_properties(pneuma_notaplugin PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR})
# named like a plugin, with a constructor that leaves a mark; in a folder of its own
add_library(pneuma_crafted MODULE plugins/crafted_plugin.cpp)
set_target_properties(pneuma_crafted PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/crafted)

pneuma_add_test(test_core
  SOURCES test_units.cpp test_yaml.cpp test_bad_input.cpp test_schedule.cpp test_run.cpp test_plugins.cpp
          test_alloc.cpp test_spsc.cpp test_basic_blocks.cpp test_cli.cpp test_signals.cpp
          test_limits.cpp test_outputs.cpp test_trust.cpp test_graph_values.cpp test_command_outputs.cpp test_unit_checks.cpp
          test_block_harness.cpp test_roles.cpp test_json_limits.cpp test_csv_table.cpp test_block_reference.cpp
          test_budgets.cpp test_listeners.cpp test_control_requests.cpp
  LIBS pneuma_test_support pneuma_alloc_counter
  LABELS core)
target_compile_definitions(test_core PRIVATE PNEUMA_TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}"
  PNEUMA_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(test_core pneuma_test pneuma_badabi pneuma_notaplugin pneuma_crafted pneuma)

# Wall-clock tests of the hardening (paced runs under hostile clients, signals, a log
# that fails mid-run; load-time scaling): never beside other tests.
pneuma_add_test(test_core_live SOURCES test_control_live.cpp test_live_outputs.cpp test_scaling.cpp
  LIBS pneuma_test_support LABELS rt SERIAL)
target_compile_definitions(test_core_live PRIVATE PNEUMA_TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}")
add_dependencies(test_core_live pneuma_test pneuma)

pneuma_add_test(test_realtime SOURCES test_realtime.cpp LIBS pneuma_test_support LABELS rt SERIAL)
target_compile_definitions(test_realtime PRIVATE PNEUMA_TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}")
add_dependencies(test_realtime pneuma_test pneuma)

# ThreadSanitizer on the SPSC queue and the logger ring (not beside ASan: they exclude
# each other). The two core sources are compiled into the test with TSan themselves.
if(NOT PNEUMA_SANITIZE)
  set(core ${PROJECT_SOURCE_DIR}/core)
  add_executable(test_tsan test_tsan.cpp ${core}/runtime/src/logger.cpp ${core}/base/src/units.cpp
                 ${core}/base/src/durations.cpp ${core}/base/src/files.cpp ${core}/base/src/text.cpp)
  target_include_directories(test_tsan PRIVATE ${core}/api/include ${core}/base/include ${core}/runtime/include
                             ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(test_tsan PRIVATE GTest::gtest GTest::gtest_main Threads::Threads Boost::headers nlohmann_json::nlohmann_json)
  target_compile_options(test_tsan PRIVATE -fsanitize=thread -g -O1)
  target_link_options(test_tsan PRIVATE -fsanitize=thread)
  set_target_properties(test_tsan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  gtest_discover_tests(test_tsan PROPERTIES LABELS "core;tsan" ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1"
                       DISCOVERY_TIMEOUT 60)
endif()

# The plugin interface digest ignores comments and layout, not declarations.
add_test(NAME Plugins.InterfaceDigestIsOfDeclarations
  COMMAND ${CMAKE_COMMAND} -DPROJECT=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/digest
          -P ${CMAKE_CURRENT_SOURCE_DIR}/digest_check.cmake)
set_tests_properties(Plugins.InterfaceDigestIsOfDeclarations PROPERTIES LABELS core)
