# trajectory: the reference shapes (pneuma_trajectory_model).
if(TARGET pneuma_trajectory)
  pneuma_add_test(test_trajectory SOURCES test_trajectory.cpp LIBS pneuma_trajectory_model LABELS trajectory)
endif()
