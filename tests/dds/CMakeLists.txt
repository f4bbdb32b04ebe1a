# The dds plugin (label dds): the blocks in one process (shared memory, UDP on 127.0.0.1),
# the wrist loop split in two processes in lockstep against the single-process run, a
# stalled publisher tripping the subscriber's graph, and interop with Cyclone DDS.
# Without Fast DDS (no plugin) or without Cyclone DDS and idlc, the tests are registered and
# skip, saying what to install. Each test case uses a DDS domain of its own (11–40) so that
# parallel ctest runs do not hear each other.
if(NOT TARGET pneuma_dds)
  add_test(NAME dds_skipped COMMAND ${CMAKE_COMMAND} -E echo
           "dds tests skipped: Fast DDS 2.9 or fastddsgen not found at configure time (apt-get install libfastrtps-dev fastddsgen)")
  set_tests_properties(dds_skipped PROPERTIES LABELS dds SKIP_REGULAR_EXPRESSION "skipped")
  return()
endif()

add_library(pneuma_dds_test_support STATIC dds_test_support.cpp)
target_include_directories(pneuma_dds_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pneuma_dds_test_support PUBLIC PNEUMA_BINARY_DIR="${PROJECT_BINARY_DIR}")

pneuma_add_test(test_dds_blocks SOURCES test_dds_blocks.cpp
  LIBS pneuma_dds_io pneuma_testing pneuma_dds_test_support LABELS dds)

# Two pneuma processes: the pneuma CLI and the configs of configs/dds/.
pneuma_add_test(test_dds_split SOURCES test_dds_split.cpp
  LIBS pneuma_dds_test_support pneuma_base LABELS dds SERIAL)
target_compile_definitions(test_dds_split PRIVATE PNEUMA_EXE="$<TARGET_FILE:pneuma>"
  PNEUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_dds_split pneuma)

include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)  # the peer is a C program, as Cyclone DDS users write them
  find_package(CycloneDDS 0.10 QUIET)
endif()
find_program(PNEUMA_IDLC idlc)
if(CycloneDDS_FOUND AND PNEUMA_IDLC)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/cyclone_gen)
  set(idl ${PROJECT_SOURCE_DIR}/plugins/dds/idl/ros2_msgs.idl)
  add_custom_command(OUTPUT ${gen}/ros2_msgs.c ${gen}/ros2_msgs.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND ${PNEUMA_IDLC} -x final -o ${gen} ${idl}
    DEPENDS ${idl} COMMENT "idlc: Cyclone DDS type support from ros2_msgs.idl" VERBATIM)
  add_executable(cyclone_peer cyclone_peer.c ${gen}/ros2_msgs.c)
  target_include_directories(cyclone_peer PRIVATE ${gen})
  target_link_libraries(cyclone_peer PRIVATE CycloneDDS::ddsc)
  set_target_properties(cyclone_peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  pneuma_add_test(test_dds_interop SOURCES test_dds_interop.cpp
    LIBS pneuma_dds_io pneuma_testing pneuma_dds_test_support LABELS dds SERIAL)
  target_compile_definitions(test_dds_interop PRIVATE PNEUMA_CYCLONE_PEER="$<TARGET_FILE:cyclone_peer>")
  add_dependencies(test_dds_interop cyclone_peer)
  # A measurement, not a test: endpoint discovery between the links and Cyclone DDS.
  add_executable(dds_discovery_time dds_discovery_time.cpp)
  target_link_libraries(dds_discovery_time PRIVATE pneuma_dds_io pneuma_dds_test_support)
  target_compile_definitions(dds_discovery_time PRIVATE PNEUMA_CYCLONE_PEER="$<TARGET_FILE:cyclone_peer>")
  set_target_properties(dds_discovery_time PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  add_dependencies(dds_discovery_time cyclone_peer)
else()
  add_test(NAME dds_interop_skipped COMMAND ${CMAKE_COMMAND} -E echo
           "dds interop test skipped: Cyclone DDS or idlc not found at configure time (apt-get install cyclonedds-dev cyclonedds-tools)")
  set_tests_properties(dds_interop_skipped PROPERTIES LABELS dds SKIP_REGULAR_EXPRESSION "skipped")
endif()
