# The pneuma command: option parsing, printing and exit codes for every command. The work
# is done by libraries with entry points: pneuma_runtime and pneuma_services (core/), pneuma_reproduce (tools/reproduce,
# reproduce::run) and pneuma_identify (identification/, ident::run_job), each front-end
# compiled in only when its library is part of the build.
add_executable(pneuma main.cpp commands.cpp cmd_run.cpp cmd_control.cpp cmd_new_plugin.cpp cmd_test.cpp cmd_log.cpp)
# new-plugin copies templates/plugin: installed to share/pneuma/templates, this folder for a build tree
target_compile_definitions(pneuma PRIVATE PNEUMA_TEMPLATE_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/templates/plugin")
target_link_libraries(pneuma PRIVATE pneuma_services pneuma_record pneuma_graphtest Boost::program_options)
if(TARGET pneuma_reproduce)
  target_sources(pneuma PRIVATE cmd_reproduce.cpp)
  target_link_libraries(pneuma PRIVATE pneuma_reproduce)
  target_compile_definitions(pneuma PRIVATE PNEUMA_HAVE_REPRODUCE)
endif()
target_sources(pneuma PRIVATE cmd_sweep.cpp cmd_freqresp.cpp)
target_link_libraries(pneuma PRIVATE pneuma_sweep_report)
if(TARGET pneuma_identify)
  target_sources(pneuma PRIVATE cmd_identify.cpp)
  target_link_libraries(pneuma PRIVATE pneuma_identify)
  target_compile_definitions(pneuma PRIVATE PNEUMA_HAVE_IDENTIFY)
endif()
if(TARGET pneuma_live)
  target_sources(pneuma PRIVATE cmd_view.cpp)
  target_link_libraries(pneuma PRIVATE pneuma_live)
  target_compile_definitions(pneuma PRIVATE PNEUMA_HAVE_LIVE)
endif()
get_property(plugins GLOBAL PROPERTY PNEUMA_PLUGINS)
if(plugins)
  add_dependencies(pneuma ${plugins})
endif()

# docs/blocks.md, the block reference, from the code (a test checks it is current)
add_custom_target(docs_blocks
  COMMAND ${CMAKE_COMMAND} -E env PNEUMA_PLUGIN_PATH=${PNEUMA_PLUGIN_DIR} $<TARGET_FILE:pneuma> blocks --markdown
          > ${PROJECT_SOURCE_DIR}/docs/blocks.md
  DEPENDS pneuma COMMENT "docs/blocks.md from pneuma blocks --markdown" VERBATIM)
