# pneuma_add_plugin(NAME SOURCES file... [LIBS target...] [DEFINITIONS def...] [OUTPUT_DIR dir])
# Builds pneuma_NAME.so (in OUTPUT_DIR, default PNEUMA_PLUGIN_DIR or <build>/plugins):
# hidden visibility and -fno-gnu-unique so that the library can really be unloaded and a
# rebuilt copy reloaded (DESIGN.md §3), --no-undefined because a plugin links nothing of
# pneuma (it sees the API headers only, target pneuma::api, whose compile definitions
# carry the interface digest and the version that the loader checks). Block types of
# this library are named NAME.TYPE in graphs. A plugin in the default folder is
# installed to <prefix>/lib/pneuma/plugins, where the installed pneuma looks for it.
# The same file serves the source tree and, installed, find_package(pneuma).
function(pneuma_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIR" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  set(install_it OFF)
  if(NOT P_OUTPUT_DIR)
    set(install_it ON)
    if(PNEUMA_PLUGIN_DIR)
      set(P_OUTPUT_DIR ${PNEUMA_PLUGIN_DIR})
    else()
      set(P_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
    endif()
  endif()
  add_library(pneuma_${name} MODULE ${P_SOURCES})
  target_link_libraries(pneuma_${name} PRIVATE pneuma::api ${P_LIBS})
  target_compile_options(pneuma_${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  target_compile_definitions(pneuma_${name} PRIVATE ${P_DEFINITIONS})
  target_compile_features(pneuma_${name} PRIVATE cxx_std_20)
  # clang's sanitizer runtimes live in the executable, and a shared library leaves their
  # symbols to the loader: --no-undefined cannot hold there (gcc links libasan.so instead).
  set(no_undefined -Wl,--no-undefined)
  if(PNEUMA_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(no_undefined "")
  endif()
  target_link_options(pneuma_${name} PRIVATE ${no_undefined} -Wl,-z,now)
  set_target_properties(pneuma_${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON
    LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR})
  set_property(GLOBAL APPEND PROPERTY PNEUMA_PLUGINS pneuma_${name})
  if(install_it)
    install(TARGETS pneuma_${name} LIBRARY DESTINATION lib/pneuma/plugins COMPONENT runtime)
  endif()
endfunction()

# pneuma_plugin_visibility(TARGET): the plugin rules (hidden visibility, -fno-gnu-unique)
# for a static library that is linked into a plugin, so that the plugin stays unloadable.
function(pneuma_plugin_visibility target)
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    POSITION_INDEPENDENT_CODE ON)
endfunction()
