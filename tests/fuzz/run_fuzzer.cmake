# One fuzz test (pneuma_add_fuzzer in cmake/Pneuma.cmake): the regression inputs once
# each, then SECONDS of fuzzing from the committed corpus and the regression inputs.
#   cmake -DFUZZER=bin -DNAME=n -DWORK=dir -DCORPUS=dir -DREGRESSIONS=dir -DSECONDS=s -DMAX_LEN=b -P run_fuzzer.cmake
# libFuzzer writes what it adds to the corpus into WORK (the build tree; the committed
# corpus is only read) and a finding to WORK/findings/, named by its kind (crash-, leak-,
# timeout-, oom-, slow-unit-); the test then fails, naming the file. The harnesses' own
# files go to a private folder under WORK/tmp ($TMPDIR).
foreach(v FUZZER NAME WORK CORPUS REGRESSIONS SECONDS MAX_LEN)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${v}=... is missing")
  endif()
endforeach()
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/findings ${WORK}/tmp)
set(ENV{TMPDIR} ${WORK}/tmp)
# every input is small: ten seconds for one is a hang, even under ASan on a loaded machine
file(GLOB before ${WORK}/findings/*)
set(common -timeout=10 -rss_limit_mb=512 -malloc_limit_mb=512 -artifact_prefix=${WORK}/findings/)

file(GLOB regressions LIST_DIRECTORIES false ${REGRESSIONS}/*)
if(regressions)
  list(SORT regressions)
  list(LENGTH regressions n)
  message(STATUS "${NAME}: ${n} regression inputs")
  execute_process(COMMAND ${FUZZER} ${common} ${regressions} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NAME}: a regression input of ${REGRESSIONS} fails again (exit ${rc}); see above")
  endif()
endif()

set(dirs ${WORK}/corpus ${CORPUS})
if(IS_DIRECTORY ${REGRESSIONS})
  list(APPEND dirs ${REGRESSIONS})
endif()
message(STATUS "${NAME}: ${SECONDS} s of fuzzing from ${CORPUS}")
execute_process(COMMAND ${FUZZER} ${common} -max_total_time=${SECONDS} -max_len=${MAX_LEN} -print_final_stats=1
                        ${dirs} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(GLOB found ${WORK}/findings/*)
  if(before)
    list(REMOVE_ITEM found ${before})
  endif()
  message(FATAL_ERROR "${NAME}: libFuzzer found an input that fails (exit ${rc}): ${found}\n"
          "Reproduce with: ${FUZZER} FILE; keep it as ${REGRESSIONS}/<what it is> once fixed.")
endif()
