pneuma_add_test(test_core SOURCES test_units.cpp LIBS pneuma_testing LABELS core)
