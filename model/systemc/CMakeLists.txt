# The SystemC model of the block: the parts of the paper's Fig. 1 as modules,
# joined by member-function calls from one SC_METHOD in the top; and the
# stream wrapper around it (BrdfStream); the segmented quadratic (BrdfSeg).
add_library(brdf_sc
  brdf_sc/brdf_block.cpp
  brdf_sc/brdf_block_pipe.cpp
  brdf_sc/brdf_stream.cpp
  brdf_sc/brdf_seg.cpp
)
target_include_directories(brdf_sc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:include>)
# SystemC and its datatypes, for the model and for every build of it
# (tb/mutation builds mutated copies).
add_library(brdf_systemc INTERFACE)
target_link_libraries(brdf_systemc INTERFACE PkgConfig::SYSTEMC)
if(BRDF_SANITIZE)
  # SystemC 2.3.4's sc_int sign-extends by shifting a negative value left
  # (sc_int_base.h, extend_sign), undefined before C++20 and reported by
  # UBSan in every file that computes with sc_int; the rest of UBSan stays.
  target_compile_options(brdf_systemc INTERFACE -fno-sanitize=shift-base)
endif()
target_link_libraries(brdf_sc PUBLIC brdf_systemc brdf_io)

