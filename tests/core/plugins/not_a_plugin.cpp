// A shared library without pneuma's entry point.
extern "C" int not_a_pneuma_plugin() { return 42; }
