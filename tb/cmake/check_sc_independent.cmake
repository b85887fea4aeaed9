# cmake -DSC_DIR=<model/systemc/brdf_sc> "-DHEADER_DIRS=<model/golden>;<model/io>" -P check_sc_independent.cmake
#
# The SystemC model is a second implementation: it may share with the golden
# model its formats and the PROM image loader, never its arithmetic. Fails
# when a file of the model reaches, directly or through another header, a
# golden header other than those, or names the golden arithmetic.
cmake_policy(SET CMP0057 NEW)  # IN_LIST
set(allowed brdf/format.h brdf/prom.h brdf/prom_image.h)
file(GLOB sources ${SC_DIR}/*.h ${SC_DIR}/*.cpp)
set(queue ${sources})
set(seen)
while(queue)
  list(POP_FRONT queue file)
  file(READ ${file} text)
  if(file IN_LIST sources AND text MATCHES "fixed::|squarings_(a|j|word_bits)\\(|square_stage|spec_squarings")
    message(FATAL_ERROR "${file}: uses the golden arithmetic (${CMAKE_MATCH_0}); expected its own")
  endif()
  string(REGEX MATCHALL "#include \"brdf/[a-z_]+\\.h\"" includes "${text}")
  foreach(inc IN LISTS includes)
    string(REGEX REPLACE "#include \"(.*)\"" "\\1" header "${inc}")
    if(NOT header IN_LIST allowed)
      message(FATAL_ERROR "${file}: includes ${header}; expected only ${allowed}")
    endif()
    if(NOT header IN_LIST seen)
      list(APPEND seen ${header})
      foreach(dir IN LISTS HEADER_DIRS)
        if(EXISTS ${dir}/${header})
          list(APPEND queue ${dir}/${header})
        endif()
      endforeach()
    endif()
  endforeach()
endwhile()
list(LENGTH sources count)
message(STATUS "independent: ${count} files of the SystemC model reach only ${seen}")
