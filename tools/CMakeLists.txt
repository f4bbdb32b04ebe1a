add_subdirectory(cli)
if(PNEUMA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
