# Install rules and the relocatable CMake package: find_package(gouge CONFIG) gives gouge::core,
# gouge::stats, gouge::experiment and gouge::campaign.
include(CMakePackageConfigHelpers)
set(GOUGE_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/gouge")

install(DIRECTORY include/gouge TYPE INCLUDE)
install(FILES "${PROJECT_BINARY_DIR}/include/gouge/version.hpp" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/gouge")
install(TARGETS gouge_core gouge_stats gouge_experiment gouge_campaign EXPORT gougeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gougeTargets NAMESPACE gouge:: DESTINATION "${GOUGE_CMAKE_DIR}")

configure_package_config_file(cmake/gougeConfig.cmake.in
  "${PROJECT_BINARY_DIR}/gougeConfig.cmake" INSTALL_DESTINATION "${GOUGE_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/gougeConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/gougeConfig.cmake" "${PROJECT_BINARY_DIR}/gougeConfigVersion.cmake"
        DESTINATION "${GOUGE_CMAKE_DIR}")
