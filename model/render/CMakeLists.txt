# brdf-render: scenes rendered through the block (docs/render.md).
if(NOT BRDF_RENDER)
  return()
endif()
find_package(PNG REQUIRED)
find_package(embree 3.13 REQUIRED)
find_package(tinyobjloader REQUIRED)

# Scene parsing, ray casting, culling, the golden engine and PNG encoding:
# everything but the simulators, so that unit tests need no SystemC kernel.
add_library(brdf_render STATIC scene.cpp mesh.cpp meshgen.cpp bvh.cpp bare_cast.cpp trace.cpp cull.cpp engines.cpp image.cpp)
target_include_directories(brdf_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brdf_render PUBLIC brdf_golden brdf_io embree PRIVATE
                      tinyobjloader::tinyobjloader brdf_common nlohmann_json::nlohmann_json
                      PNG::PNG Threads::Threads)

# The frame through the engines: the golden datapath, the SystemC model and
# the Verilated RTL (brdf-render in tools/ is its command line).
add_library(brdf_render_engines STATIC render.cpp sc_engine.cpp rtl_engine.cpp)
target_link_libraries(brdf_render_engines PRIVATE brdf_common PUBLIC brdf_render brdf_sc brdf_io PkgConfig::SYSTEMC
                      Threads::Threads)
# The RTL (brdf_rtl_k0) reads the committed image, loaded at run time; every
# engine is given the same file (rtl_prom_file()).
target_compile_definitions(brdf_render_engines PRIVATE BRDF_RENDER_PROM_FILE="${BRDF_ROM_DIR}/a_coeffs.hex")
target_link_libraries(brdf_render_engines PUBLIC brdf_rtl_k0)

