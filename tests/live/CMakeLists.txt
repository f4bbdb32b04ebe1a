# The live page in a real browser: Debian's chromium headless, driven over the DevTools
# pipe by tools/live/cdp.py (Python's standard library only). Skipped (exit 77) with a
# message when no chromium is installed. Screenshots in this folder of the build tree.
if(NOT TARGET pneuma_live)
  return()
endif()
pneuma_add_test(test_live_hub SOURCES test_live_hub.cpp LIBS pneuma_live LABELS live)
pneuma_add_test(test_live_server SOURCES test_live_server.cpp LIBS pneuma_live pneuma_test_support LABELS live)
find_program(PNEUMA_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)  # Debian's, not a pyenv one
if(NOT PNEUMA_SYSTEM_PYTHON3)
  message(STATUS "tests/live: no /usr/bin/python3, the live page test is left out")
  return()
endif()
add_test(NAME live.browser
         COMMAND ${PNEUMA_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_live.py --pneuma $<TARGET_FILE:pneuma>
                 --graph ${CMAKE_CURRENT_SOURCE_DIR}/live_demo.yaml --out ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(live.browser PROPERTIES LABELS live SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
add_test(NAME live.control_messages
         COMMAND ${PNEUMA_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_live_control_messages.py --pneuma $<TARGET_FILE:pneuma>
                 --graph ${CMAKE_CURRENT_SOURCE_DIR}/live_demo.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/control_messages)
set_tests_properties(live.control_messages PROPERTIES LABELS live TIMEOUT 600)
add_test(NAME live.connection_flood
         COMMAND ${PNEUMA_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_live_flood.py --pneuma $<TARGET_FILE:pneuma>
                 --graph ${CMAKE_CURRENT_SOURCE_DIR}/live_demo.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/connection_flood)
set_tests_properties(live.connection_flood PROPERTIES LABELS live SKIP_RETURN_CODE 77 TIMEOUT 600)
