# The `pneuma` Python module: pybind11 (Debian's pybind11-dev, CONFIG mode)
# against Debian's /usr/bin/python3 (numpy, pandas from apt). Built into
# build/python/pneuma/ (the C++ part _pneuma*.so beside the pure-Python files), so that
# PYTHONPATH=build/python imports it from the build tree; installed to
# lib/python3/dist-packages/pneuma (component runtime: in the pneuma DEB).
# PNEUMA_WITH_PYTHON (cmake/PneumaOptions.cmake); the module binds what the build has:
# identification only with PNEUMA_HAVE_IDENTIFY.
# pneuma_python_imports(OUT "numpy, pandas"): OUT is true when the interpreter imports them
# (also used by tests/python)
function(pneuma_python_imports out modules)
  execute_process(COMMAND ${PNEUMA_PYTHON_EXECUTABLE} -c "import ${modules}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(${out} ON PARENT_SCOPE)
  else()
    set(${out} OFF PARENT_SCOPE)
  endif()
endfunction()
pneuma_optional_wanted(PYTHON want)
if(want AND NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, with numpy/pandas; not a pyenv one on PATH
endif()
set(found OFF)
set(why "Python 3 with its headers or pybind11 >= 2.10 was not found")
if(want)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    # the interpreter, for tests/python too: find_package's Python3_EXECUTABLE is a
    # variable of this directory only
    set(PNEUMA_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the Python the module is built for")
    pneuma_python_imports(have_numpy "numpy")
    if(have_numpy)
      set(found ON)
    else()
      set(why "${Python3_EXECUTABLE} has no numpy")
    endif()
  endif()
endif()
pneuma_optional_result(PYTHON "${found}" "${why}")
if(NOT PNEUMA_HAVE_PYTHON)
  return()
endif()

set(PNEUMA_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "the folder to put on PYTHONPATH")
pybind11_add_module(_pneuma src/module.cpp src/graph.cpp src/sweep_bind.cpp src/freqresp_bind.cpp)
target_link_libraries(_pneuma PRIVATE pneuma_services pneuma_analysis pneuma_record)
if(PNEUMA_HAVE_IDENTIFY)
  target_sources(_pneuma PRIVATE src/identify_bind.cpp)
  target_link_libraries(_pneuma PRIVATE pneuma_identify)
  target_compile_definitions(_pneuma PRIVATE PNEUMA_HAVE_IDENTIFY)
endif()
set_target_properties(_pneuma PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PNEUMA_PYTHON_DIR}/pneuma)
get_property(plugins GLOBAL PROPERTY PNEUMA_PLUGINS)
if(plugins)
  add_dependencies(_pneuma ${plugins})
endif()
set(py_sources __init__.py sweep.py)
set(py_outputs "")
foreach(f IN LISTS py_sources)
  add_custom_command(OUTPUT ${PNEUMA_PYTHON_DIR}/pneuma/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/pneuma/${f} ${PNEUMA_PYTHON_DIR}/pneuma/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pneuma/${f})
  list(APPEND py_outputs ${PNEUMA_PYTHON_DIR}/pneuma/${f})
endforeach()
add_custom_target(pneuma_python ALL DEPENDS ${py_outputs})
add_dependencies(_pneuma pneuma_python)

set(PNEUMA_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "where `cmake --install` puts the pneuma package")
install(TARGETS _pneuma LIBRARY DESTINATION ${PNEUMA_PYTHON_INSTALL_DIR}/pneuma COMPONENT runtime)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/pneuma/__init__.py ${CMAKE_CURRENT_SOURCE_DIR}/pneuma/sweep.py
  DESTINATION ${PNEUMA_PYTHON_INSTALL_DIR}/pneuma COMPONENT runtime)
