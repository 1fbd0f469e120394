# CMake package config so that applications can
#   find_package(PreIntegration REQUIRED)
#   target_link_libraries(app PRIVATE PreIntegration::PreIntegration)
include(CMakePackageConfigHelpers)
set(_preint_cmake_dest "${CMAKE_INSTALL_LIBDIR}/cmake/PreIntegration")

configure_package_config_file(
  "${CMAKE_CURRENT_SOURCE_DIR}/PreIntegrationConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${_preint_cmake_dest}/PreIntegrationConfig.cmake"
  INSTALL_DESTINATION "${_preint_cmake_dest}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${_preint_cmake_dest}/PreIntegrationConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMajorVersion)

install(FILES
  "${CMAKE_BINARY_DIR}/${_preint_cmake_dest}/PreIntegrationConfig.cmake"
  "${CMAKE_BINARY_DIR}/${_preint_cmake_dest}/PreIntegrationConfigVersion.cmake"
  DESTINATION "${_preint_cmake_dest}"
  COMPONENT development)

# find_package calls the module's external dependencies need (OpenImageIO when the
# image-stack reader is built); PreIntegrationConfig.cmake includes this file.
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${_preint_cmake_dest}"
  FILE_NAME         "PreIntegration-vtk-module-find-packages.cmake"
  MODULES           ${preint_modules})
