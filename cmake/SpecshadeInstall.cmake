# Installable package: find_package(specshade) gives one target per layer, specshade::spectral,
# ::image, ::shading, ::analysis and ::report (each links the ones below it). The public
# headers are installed by specshade_add_library (cmake/SpecshadeLibrary.cmake).
include(CMakePackageConfigHelpers)

set(SPECSHADE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/specshade)

get_property(SPECSHADE_LIBRARIES GLOBAL PROPERTY SPECSHADE_LIBRARIES)
install(TARGETS ${SPECSHADE_LIBRARIES} EXPORT specshadeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/specshade
        FILES_MATCHING PATTERN "*.csv" PATTERN "*.md")
install(EXPORT specshadeTargets NAMESPACE specshade:: DESTINATION ${SPECSHADE_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/specshadeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/specshadeConfig.cmake INSTALL_DESTINATION ${SPECSHADE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/specshadeConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/specshadeConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/specshadeConfigVersion.cmake
        DESTINATION ${SPECSHADE_CMAKE_DIR})
