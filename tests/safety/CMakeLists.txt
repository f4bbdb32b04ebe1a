# safety: the supervisor's trips and latch (pneuma_safety_model).
if(TARGET pneuma_safety)
  pneuma_add_test(test_safety SOURCES test_supervisor.cpp LIBS pneuma_safety_model LABELS safety)
endif()
