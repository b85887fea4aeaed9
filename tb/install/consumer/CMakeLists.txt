# A user's project against an installed brdf package (tb/install): the
# SystemC model through its ports, checked against the golden datapath.
cmake_minimum_required(VERSION 3.16)
project(brdf_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(brdf 1 CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE brdf::systemc brdf::golden)
target_compile_definitions(consumer PRIVATE BRDF_IMAGE="${brdf_ROM_DIR}/a_coeffs.hex")
