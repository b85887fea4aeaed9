# cmake -DREADME=<README.md> -DBIN=<build/bin> -DWORK=<dir> -P readme_commands.cmake
# Runs the README's commands that compare the two models' waveforms, as
# they are written there (build/bin/ made BIN/), in WORK: the lockstep run
# that writes a.vcd and b.vcd, then the brdf-vcddiff that compares them.
# Fails unless both are in the README, both exit 0, and brdf-vcddiff finds
# the 60 signals the models share equal.
# Only the candidate lines: a CMake list of every line would merge those
# after an unbalanced '['.
file(STRINGS "${README}" lines REGEX "^    build/bin/brdf-(lockstep|vcddiff) ")
set(found_lockstep "")
set(found_vcddiff "")
foreach(line IN LISTS lines)
  if(line MATCHES "^    (build/bin/brdf-lockstep .*--trace-rtl a\\.vcd.*)$")
    set(found_lockstep "${CMAKE_MATCH_1}")
  elseif(line MATCHES "^    (build/bin/brdf-vcddiff a\\.vcd b\\.vcd.*)$")
    set(found_vcddiff "${CMAKE_MATCH_1}")
  endif()
endforeach()
foreach(what lockstep vcddiff)
  if(found_${what} STREQUAL "")
    message(FATAL_ERROR "${README}: no indented command 'build/bin/brdf-${what} ...' of a.vcd and b.vcd")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
foreach(what lockstep vcddiff)
  string(REGEX REPLACE "^build/bin/" "${BIN}/" command "${found_${what}}")
  separate_arguments(command UNIX_COMMAND "${command}")
  message("README: ${found_${what}}")
  execute_process(COMMAND ${command} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "the README's brdf-${what} command exited ${rc}, expected 0")
  endif()
endforeach()
if(NOT out MATCHES "same: 60 signals equal over 100 cycles")
  message(FATAL_ERROR "the README's brdf-vcddiff did not find the 60 shared signals equal")
endif()
