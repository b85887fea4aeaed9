# cmake -DDIR=<dir> -DEXPECT_RC=<code> [-DEXPECT_REGEX=<regex;...>]
#       [-DEXPECT_STDERR_LINES=<k>] [-DEXPECT_FILES=<name;...>]
#       -P render_case.cmake -- <command> [args...]
# Empties DIR (the command writes its outputs there), runs the command with
# the checks of tb/cmake/expect.cmake (exit code, regexes, stderr lines when
# not empty), then fails unless DIR holds exactly the files EXPECT_FILES:
# nothing more (no temporary left behind, no waveform not asked for),
# nothing less (none at all for bad input).
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
if("${EXPECT_STDERR_LINES}" STREQUAL "")
  unset(EXPECT_STDERR_LINES)
  unset(EXPECT_STDERR_LINES CACHE)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/../cmake/expect.cmake)
file(GLOB left RELATIVE "${DIR}" LIST_DIRECTORIES true "${DIR}/*" "${DIR}/.*")
list(SORT left)
set(want ${EXPECT_FILES})
list(SORT want)
if(NOT "${left}" STREQUAL "${want}")
  message(FATAL_ERROR "expected exactly the files '${want}' in ${DIR}, found '${left}'")
endif()
