# The pneuma Python module's tests: pytest under Debian's /usr/bin/python3, one
# ctest per file, label `python`. They import the module from the build tree (PYTHONPATH,
# which the Dask test also hands to its workers) and compare with build/bin/pneuma.
# Without the module (no pybind11 or numpy at configure) or without pytest/pandas, each
# test is registered to report itself skipped, saying why, rather than to fail.
set(py_tests test_run test_errors test_sweep test_dask test_identify_gil test_read_log test_freqresp)
set(why "")
if(NOT PNEUMA_HAVE_PYTHON)
  set(why "the pneuma Python module was not built (pybind11-dev, python3-dev or python3-numpy missing at configure)")
else()
  pneuma_python_imports(have_test_modules "pytest, pandas")
  if(NOT have_test_modules)
    set(why "${PNEUMA_PYTHON_EXECUTABLE} lacks pytest or pandas (apt-get install python3-pytest python3-pandas)")
  endif()
endif()
foreach(t IN LISTS py_tests)
  set(skip "${why}")
  if(NOT skip AND t STREQUAL "test_identify_gil" AND NOT PNEUMA_HAVE_IDENTIFY)
    set(skip "this build has no identification (PNEUMA_HAVE_IDENTIFY is off)")
  endif()
  if(skip)
    add_test(NAME python.${t} COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${skip}")
    set_tests_properties(python.${t} PROPERTIES LABELS python SKIP_REGULAR_EXPRESSION "SKIPPED:")
  else()
    add_test(NAME python.${t}
      COMMAND ${PNEUMA_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${t}.py
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(python.${t} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PNEUMA_PYTHON_DIR};PNEUMA_CLI=$<TARGET_FILE:pneuma>;PNEUMA_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  endif()
endforeach()
if(TARGET _pneuma)
  set_tests_properties(python.test_dask PROPERTIES TIMEOUT 300)
endif()
