# The PreIntegration::PreIntegration module. Sources live by job in Filters/
# (algorithms, no OpenGL) and Rendering/ (the mapper and its GLSL).
set(_filters "${CMAKE_CURRENT_SOURCE_DIR}/../Filters")
set(_rendering "${CMAKE_CURRENT_SOURCE_DIR}/../Rendering")

set(classes
  ${_filters}/vtkPreIntegrationTable)
if (PREINTEGRATION_USE_OPENIMAGEIO) # option and find_package in the top-level CMakeLists.txt
  list(APPEND classes ${_filters}/vtkOIIOImageStackReader)
endif ()

set(private_classes)
set(sources
  ${_filters}/vtkPreIntegrationTableInternals.cxx)
set(private_headers
  ${_filters}/vtkPreIntegrationTableInternals.h)

vtk_module_add_module(PreIntegration::PreIntegration
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(PreIntegration::PreIntegration
  PUBLIC "$<BUILD_INTERFACE:${_filters}>" "$<BUILD_INTERFACE:${_rendering}>")

if (PREINTEGRATION_USE_OPENIMAGEIO)
  # Private: OIIO types stay out of the public headers. Not PRIVATE in find_package terms,
  # so the installed package config finds OpenImageIO for consumers, which some platforms'
  # linkers need for a shared library's private shared dependencies.
  vtk_module_find_package(PACKAGE OpenImageIO VERSION 2.2 CONFIG_MODE)
  vtk_module_link(PreIntegration::PreIntegration PRIVATE OpenImageIO::OpenImageIO)
endif ()
