# The impedance controllers: one test per equation (models only); the other plugins of the
# loop are tested in tests/NAME/ (mfac, kinematics, trajectory, safety). Then graph-level
# tests across plugins (blocks + plant).
pneuma_add_test(test_control
  SOURCES test_lyapunov.cpp test_hammerstein_law.cpp test_adaptive_law.cpp test_impedance.cpp
          test_judger.cpp test_approach_guard.cpp
  LIBS pneuma_impedance_model
  LABELS control)

# Graph-level tests of the control blocks on plants made of basic blocks.
pneuma_add_test(test_control_graph
  SOURCES test_graph_blocks.cpp test_graph_safety.cpp
  LIBS pneuma_test_support
  LABELS control graph)

# bench_control's hand-written chain computes what its graph computes (tools/bench).
if(TARGET pneuma_kinematics_model AND TARGET pneuma_mfac_model AND TARGET pneuma_model_waveforms)
  pneuma_add_test(test_bench_chain SOURCES test_bench_chain.cpp
    LIBS pneuma_test_support pneuma_impedance_model pneuma_kinematics_model pneuma_mfac_model pneuma_model_waveforms
    LABELS control)
  target_include_directories(test_bench_chain PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench)
endif()

# Acceptance on the ideal servo (plant.servo) and on the pneumatic wrist: need the plant,
# sensors, valve_pwm and pneumatic plugins (and the reproduction's metrics).
if(TARGET pneuma_plant)
  pneuma_add_test(test_control_servo SOURCES test_graph_servo.cpp LIBS pneuma_test_support LABELS control graph)
endif()
if(TARGET pneuma_plant AND TARGET pneuma_sensors)
  # The working HA's α under F/T noise over 10 minutes simulated.
  pneuma_add_test(test_control_noise SOURCES test_graph_noise.cpp LIBS pneuma_test_support LABELS control graph)
endif()
if(TARGET pneuma_plant AND TARGET pneuma_sensors AND TARGET pneuma_valve_pwm AND TARGET pneuma_pneumatic)
  pneuma_add_test(test_control_wrist SOURCES test_graph_wrist.cpp test_graph_wrist_contact.cpp test_graph_wrist_approach.cpp test_graph_wrist_floor.cpp test_graph_wrist_loop.cpp
    LIBS pneuma_test_support pneuma_analysis LABELS control graph slow)
endif()

# No heap allocation while the paper's graphs step (needs every plugin of the loop).
if(TARGET pneuma_plant AND TARGET pneuma_sensors AND TARGET pneuma_valve_pwm)
  pneuma_add_test(test_alloc_paper SOURCES test_alloc_paper.cpp LIBS pneuma_test_support pneuma_alloc_counter LABELS control)
endif()
