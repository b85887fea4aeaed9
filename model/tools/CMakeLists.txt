# The user-facing programs, each a thin main over its library.
add_executable(brdf-promgen promgen.cpp)
target_link_libraries(brdf-promgen PRIVATE brdf_io brdf_common)

add_executable(brdf-accuracy accuracy.cpp)
target_link_libraries(brdf-accuracy PRIVATE brdf_golden brdf_common)

if(BRDF_RENDER)
  add_executable(brdf-render render.cpp)
  target_link_libraries(brdf-render PRIVATE brdf_render_engines brdf_common)
  add_executable(brdf-image-metrics image_metrics.cpp)
  target_link_libraries(brdf-image-metrics PRIVATE brdf_render brdf_common)
  add_executable(brdf-meshgen meshgen.cpp)
  target_link_libraries(brdf-meshgen PRIVATE brdf_render brdf_io brdf_common)
  add_executable(brdf-castbench castbench.cpp)
  target_link_libraries(brdf-castbench PRIVATE brdf_render brdf_common)
endif()

add_executable(brdf-figures figures.cpp)
target_link_libraries(brdf-figures PRIVATE brdf_figures brdf_common)
target_compile_definitions(brdf-figures PRIVATE
  BRDF_DEFAULT_PROM="${BRDF_ROM_DIR}/a_coeffs.hex"
  BRDF_GNUPLOT="${BRDF_GNUPLOT}"
  BRDF_PLOT_DIR="${BRDF_FIGURES_PLOT_DIR}")

add_executable(brdf-methods methods.cpp)
target_link_libraries(brdf-methods PRIVATE brdf_methods_sweep brdf_common)
target_compile_definitions(brdf-methods PRIVATE
  BRDF_GNUPLOT="${BRDF_GNUPLOT}"
  BRDF_PLOT_DIR="${BRDF_FIGURES_PLOT_DIR}")

if(BRDF_COST)
  add_executable(brdf-cost cost.cpp)
  target_link_libraries(brdf-cost PRIVATE brdf_cost brdf_common)
  target_compile_definitions(brdf-cost PRIVATE
    BRDF_COST_CONFIGS="${BRDF_COST_CONFIGS}"
    BRDF_COST_HARNESS="${BRDF_COST_HARNESS}"
    BRDF_RTL_DIR_PATH="${BRDF_RTL_DIR}"
    BRDF_COST_PLOT_DIR="${BRDF_COST_PLOT_DIR}"
    BRDF_GNUPLOT="${BRDF_COST_GNUPLOT}")
endif()

add_executable(brdf-vcddiff vcddiff.cpp)
target_link_libraries(brdf-vcddiff PRIVATE brdf_wave brdf_common)

# Deliberate edits of a waveform, for the waveform checks.
add_executable(brdf-vcdedit vcdedit.cpp)
target_link_libraries(brdf-vcdedit PRIVATE brdf_wave brdf_common)

# The certified error bound of the segmented quadratic (docs/seg.md).
add_executable(brdf-seg-bound seg_bound.cpp)
target_link_libraries(brdf-seg-bound PRIVATE brdf_io brdf_common)
target_compile_definitions(brdf-seg-bound PRIVATE BRDF_SEG_ROM_DIR="${BRDF_ROM_DIR}/seg")
