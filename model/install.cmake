# cmake --install <build> --prefix P: the golden and SystemC libraries with
# their headers, the CMake package P/lib/cmake/brdf (find_package(brdf
# CONFIG), targets brdf::golden and brdf::systemc), and the RTL and PROM
# images under P/share/brdf/ (README, "Using the block in your project").
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(brdf_golden PROPERTIES EXPORT_NAME golden)
set_target_properties(brdf_io PROPERTIES EXPORT_NAME io)
set_target_properties(brdf_sc PROPERTIES EXPORT_NAME systemc)
set_target_properties(brdf_systemc PROPERTIES EXPORT_NAME systemc_kernel)
install(TARGETS brdf_golden brdf_io brdf_sc brdf_systemc EXPORT brdfTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public headers keep their include names: brdf/..., brdf_sc/...
install(DIRECTORY ${CMAKE_SOURCE_DIR}/model/golden/brdf ${CMAKE_SOURCE_DIR}/model/io/brdf
                  ${CMAKE_SOURCE_DIR}/model/systemc/brdf_sc
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(EXPORT brdfTargets NAMESPACE brdf:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brdf)
configure_package_config_file(${CMAKE_SOURCE_DIR}/model/brdfConfig.cmake.in
  ${CMAKE_BINARY_DIR}/brdfConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brdf
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/brdfConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/brdfConfig.cmake ${CMAKE_BINARY_DIR}/brdfConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brdf)

# The RTL (the block and its stream wrapper) with their file lists and the
# FuseSoC core, which name it from share/brdf
# as from the repository root; the PROM images of every k beside it.
get_property(rtl_sources GLOBAL PROPERTY BRDF_RTL_SOURCES)
install(FILES ${rtl_sources} ${BRDF_RTL_DIR}/brdf_format.vh ${BRDF_RTL_DIR}/brdf_block.f
              ${BRDF_RTL_DIR}/brdf_block.core ${BRDF_RTL_DIR}/brdf_stream.v
              ${BRDF_RTL_DIR}/brdf_stream.f
        DESTINATION ${CMAKE_INSTALL_DATADIR}/brdf/rtl)
install(DIRECTORY ${BRDF_ROM_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/brdf/rom
        PATTERN ".gitattributes" EXCLUDE)
