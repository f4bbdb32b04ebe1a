# Unit tests of the plant, sensor and valve-PWM models (hand calculations), and graph-level
# tests that load YAML graphs of the plugins and assert on the logged signals.
file(GLOB plant_model_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*_model*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/test_plant_*.cpp)
list(FILTER plant_model_tests EXCLUDE REGEX "_graph")
set(plant_model_libs pneuma_plant_model)
foreach(lib pneuma_sensors_model pneuma_valve_pwm_model)
  if(TARGET ${lib})
    list(APPEND plant_model_libs ${lib})
  endif()
endforeach()
pneuma_add_test(test_plant_model SOURCES ${plant_model_tests} LIBS ${plant_model_libs} pneuma_testing LABELS plant)

file(GLOB plant_graph_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*_graph.cpp)
if(plant_graph_tests)
  pneuma_add_test(test_plant_graph SOURCES ${plant_graph_tests} LIBS pneuma_testing LABELS plant)
endif()
