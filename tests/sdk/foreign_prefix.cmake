# cmake -DPREFIX=<pneuma prefix> -DOUT=<copy> -P foreign_prefix.cmake: a copy of the
# installed pneuma whose CMake package says it is 0.2.99 (the version compiled into
# plugins built against it): what a plugin built against another pneuma looks like.
file(REMOVE_RECURSE ${OUT})
file(COPY ${PREFIX}/ DESTINATION ${OUT})
file(GLOB targets ${OUT}/lib/cmake/pneuma/pneumaTargets*.cmake)
set(patched OFF)
foreach(f IN LISTS targets)
  file(READ ${f} text)
  string(REGEX REPLACE "PNEUMA_BUILD_VERSION=\\\\\"[0-9.]+\\\\\"" "PNEUMA_BUILD_VERSION=\\\\\"0.2.99\\\\\"" new "${text}")
  if(NOT new STREQUAL text)
    set(patched ON)
    file(WRITE ${f} "${new}")
  endif()
endforeach()
if(NOT patched)
  message(FATAL_ERROR "no PNEUMA_BUILD_VERSION in ${OUT}/lib/cmake/pneuma/pneumaTargets*.cmake")
endif()
