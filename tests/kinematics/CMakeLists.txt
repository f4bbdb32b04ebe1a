# kinematics: the wrist's forward and inverse kinematics and eq. 22 (pneuma_kinematics_model).
if(TARGET pneuma_kinematics)
  pneuma_add_test(test_kinematics SOURCES test_kinematics.cpp LIBS pneuma_kinematics_model LABELS kinematics)
endif()
