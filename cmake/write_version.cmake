# Writes OUTPUT (a C++ header) with the project version and the git revision
# the sources were built from; run at every build, rewrites the header only
# when its text changes. Arguments: -DSOURCE_DIR= -DVERSION= -DOUTPUT=
set(revision "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE head
                  RESULT_VARIABLE failed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT failed AND head)
    set(revision ${head})
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
                    WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE changes ERROR_QUIET)
    if(changes)
      set(revision "${revision}-modified")
    endif()
  endif()
endif()
set(text "#pragma once\n// Written by cmake/write_version.cmake at build time.\n#define SIGHTLINE_VERSION \"${VERSION}\"\n#define SIGHTLINE_REVISION \"${revision}\"\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE ${OUTPUT} "${text}")
endif()
