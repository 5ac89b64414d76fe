# Writes libdem/core/version.hpp with the git revision of the source tree at
# build time (run by the dem_version_header target at every build; the file is
# rewritten only when its text changes, so an unchanged revision rebuilds
# nothing). A tree with uncommitted changes to tracked files is marked
# "+dirty", so no output can claim a commit its binary was not built from.
# Inputs: -DSRC=<source dir> -DIN=<version.hpp.in> -DOUT=<version.hpp>
#         -DPROJECT_VERSION=<x.y.z> [-DGIT_EXECUTABLE=<git>]
set(DEM_GIT_REVISION "unknown")
if(GIT_EXECUTABLE AND EXISTS "${SRC}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=12 HEAD WORKING_DIRECTORY "${SRC}"
                  OUTPUT_VARIABLE rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0 AND rev)
    set(DEM_GIT_REVISION "${rev}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" status --porcelain --untracked-files=no WORKING_DIRECTORY "${SRC}"
                    OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0 OR changes)
      set(DEM_GIT_REVISION "${rev}+dirty")
    endif()
  endif()
endif()
configure_file("${IN}" "${OUT}" @ONLY)
