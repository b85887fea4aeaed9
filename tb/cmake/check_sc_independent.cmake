# cmake -DSC_DIR=<model/systemc/brdf_sc> "-DHEADER_DIRS=<model/golden>;<model/io>" -P check_sc_independent.cmake
#
# The SystemC model is a second implementation: it may share with the golden
# model its formats and the PROM image loader, never its arithmetic. Fails
# when a file of the model reaches, directly or through another header, a
# golden header other than those, or names the golden arithmetic.
#
# The segmented quadratic's formats and its image loader sit in headers
# beside its arithmetic (brdf/seg_unit.h, which reaches brdf/fixed.h, and
# brdf/seg_image.h): those two may be included but are not followed, and
# no file of the model may name a function of seg_unit.h (or of the pow
# unit's, pow::), only its constants.
cmake_policy(SET CMP0057 NEW)  # IN_LIST
set(formats_only brdf/seg_unit.h brdf/seg_image.h)
set(allowed brdf/format.h brdf/prom.h brdf/prom_image.h ${formats_only})
set(seg_functions "address_stage|mul1_stage|mul2_stage|set_of|seg_spec|seg_unit|seg_real|seg_table|check_seg_table|fit_segment|n_range|boundary_u|map_n|one_minus|unpack|pack|mask")
file(GLOB sources ${SC_DIR}/*.h ${SC_DIR}/*.cpp)
set(queue ${sources})
set(seen)
while(queue)
  list(POP_FRONT queue file)
  file(READ ${file} text)
  if(file IN_LIST sources AND text MATCHES "fixed::|squarings_(a|j|word_bits)\\(|square_stage|spec_squarings")
    message(FATAL_ERROR "${file}: uses the golden arithmetic (${CMAKE_MATCH_0}); expected its own")
  endif()
  # Qualified, or a plain call (not part of a longer name such as
  # load_checked_seg_table), or all of seg:: made visible.
  if(file IN_LIST sources AND text MATCHES
     "(seg|pow)::(${seg_functions})[^A-Za-z0-9_]|[^A-Za-z0-9_:.>](${seg_functions}) *\\(|using namespace [a-z:]*(seg|pow)[ ;]|using [a-z:]*(seg|pow)::")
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
      if(header IN_LIST formats_only)
        continue()
      endif()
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
