# The golden reference: a(n), the double model and the bit-exact datapath.
add_library(brdf_golden
  golden/coeff.cpp
  golden/shading.cpp
  golden/prom.cpp
)
target_include_directories(brdf_golden PUBLIC golden)

add_subdirectory(tools)
add_subdirectory(systemc)
