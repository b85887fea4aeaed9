# The golden reference: a(n), the double model and the bit-exact datapath.
add_library(brdf_golden
  golden/coeff.cpp
  golden/shading.cpp
  golden/prom.cpp
  golden/prom_image.cpp
  golden/accuracy.cpp
  golden/error_sweep.cpp
  golden/squarings.cpp
  golden/methods.cpp
  golden/temp_files.cpp
)
target_include_directories(brdf_golden PUBLIC golden)
target_link_libraries(brdf_golden PRIVATE OpenSSL::Crypto nlohmann_json::nlohmann_json)

add_executable(brdf-accuracy tools/accuracy.cpp)
target_link_libraries(brdf-accuracy PRIVATE brdf_golden CLI11::CLI11)

add_subdirectory(tools)
add_subdirectory(systemc)
