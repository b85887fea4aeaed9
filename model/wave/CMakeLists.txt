# Waveforms: the VCD reader, writer and comparator (brdf-vcddiff, brdf-vcdedit
# in tools/), and the helpers every harness uses to write VCD or FST.
# gtkwave's converters, for FST waveforms; without them, asking for one
# fails at run time saying so.
find_program(BRDF_FST2VCD fst2vcd)
find_program(BRDF_VCD2FST vcd2fst)
foreach(tool FST2VCD VCD2FST)
  if(NOT BRDF_${tool})
    string(TOLOWER ${tool} name)
    set(BRDF_${tool} ${name})
  endif()
endforeach()

add_library(brdf_wave vcd.cpp compare.cpp diff_report.cpp edit.cpp wave_io.cpp)
target_include_directories(brdf_wave PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# brdf_io: temp_files, the cleanup of temporaries on an interrupt;
# brdf_common: the runs of fst2vcd and vcd2fst.
target_link_libraries(brdf_wave PUBLIC brdf_io PRIVATE brdf_common)
target_compile_definitions(brdf_wave PRIVATE BRDF_FST2VCD="${BRDF_FST2VCD}"
                                             BRDF_VCD2FST="${BRDF_VCD2FST}")
