# Coverage-guided fuzzing of pneuma's parsers (docs/fuzzing.md; cmake/Pneuma.cmake,
# pneuma_add_fuzzer): one harness per parser, its seed corpus in corpus/NAME/, every
# finding kept in regressions/NAME/. Fuzzed for 20 s each in the asan preset (clang,
# PNEUMA_FUZZ: pneuma's own code compiled with -fsanitize=fuzzer-no-link); replayed from
# the corpus and the regressions in every other build. Another target is one more
# pneuma_add_fuzzer() here (and a harness, a corpus folder).
set(graph_defs PNEUMA_FUZZ_BASIC_PLUGIN="$<TARGET_FILE:pneuma_basic>")

pneuma_add_fuzzer(graph_loader SOURCES graph_loader.cpp LIBS pneuma_runtime DEFINITIONS ${graph_defs})
pneuma_add_fuzzer(units SOURCES units.cpp LIBS pneuma_base MAX_LEN 256)
pneuma_add_fuzzer(control_request SOURCES control_request.cpp LIBS pneuma_services DEFINITIONS ${graph_defs})
pneuma_add_fuzzer(test_file SOURCES test_file.cpp LIBS pneuma_graphtest DEFINITIONS ${graph_defs} LABELS graphtest)
# identification needs Ceres for its fits only: the readers of the job and of its data
# are compiled here from their sources, so that the target builds where Ceres is not (the
# asan preset leaves identification/ out).
set(ident ${PROJECT_SOURCE_DIR}/identification)
pneuma_add_fuzzer(identify_job
  SOURCES identify_job.cpp ${ident}/src/job.cpp ${ident}/src/dataset.cpp ${ident}/src/filters.cpp
  INCLUDES ${ident}/include
  LIBS pneuma_base Eigen3::Eigen pneuma_model_hammerstein
  LABELS ident)
foreach(t graph_loader control_request test_file)
  if(TARGET fuzz_${t})
    add_dependencies(fuzz_${t} pneuma_basic)
  endif()
endforeach()
# the live page's server (HTTP requests and WebSocket messages), where the build has it
if(TARGET pneuma_live)
  set(live_src ${PROJECT_SOURCE_DIR}/tools/live)
  pneuma_add_fuzzer(http_request SOURCES http_request.cpp INCLUDES ${live_src} LIBS pneuma_live LABELS live MAX_LEN 20000)
  pneuma_add_fuzzer(ws_message SOURCES ws_message.cpp INCLUDES ${live_src} LIBS pneuma_live LABELS live MAX_LEN 8192)
endif()
