# The PROM generator and the accuracy summary.
add_executable(brdf-promgen promgen.cpp)
target_link_libraries(brdf-promgen PRIVATE brdf_golden CLI11::CLI11)
