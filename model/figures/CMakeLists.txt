# The accuracy figures: the paper's figures from the golden model and the
# Verilated RTL (brdf-figures), the accuracy of every method and of k
# squarings (brdf-methods); their mains are in tools/. scripts/figures
# regenerates docs/figures/ with them.
find_program(BRDF_GNUPLOT gnuplot)
if(NOT BRDF_GNUPLOT)
  set(BRDF_GNUPLOT gnuplot)  # the PNG tests then fail saying so
endif()

# CSV files and gnuplot, for these figures and for the cost report.
add_library(brdf_plot STATIC plot.cpp)
target_include_directories(brdf_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_plot PUBLIC brdf_golden brdf_io)
# The comparison of the methods of computing cos^n (brdf-methods).
add_library(brdf_methods_sweep STATIC methods_sweep.cpp)
target_link_libraries(brdf_methods_sweep PUBLIC brdf_plot brdf_methods brdf_common)
set(BRDF_FIGURES_PLOT_DIR ${CMAKE_CURRENT_SOURCE_DIR}/plots PARENT_SCOPE)
# The RTL's sweep over cos codes. The image is chosen at run time (and a
# fault planted in the RTL's copy alone): the driver of model/verilated.
add_library(brdf_figures STATIC rtl_sweep.cpp)
target_link_libraries(brdf_figures PUBLIC brdf_plot brdf_rtl_k0)
