# cmake -DPATH=<file> -P expect_absent.cmake: fails when the file exists
# (a failed run must leave its output folder as it was).
if(EXISTS "${PATH}")
  message(FATAL_ERROR "${PATH}: expected no such file after a failed run")
endif()
