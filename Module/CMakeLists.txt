# The PreIntegration::PreIntegration module. Sources live by job in Filters/
# (algorithms, no OpenGL) and Rendering/ (the mapper and its GLSL).
set(_filters "${CMAKE_CURRENT_SOURCE_DIR}/../Filters")
set(_rendering "${CMAKE_CURRENT_SOURCE_DIR}/../Rendering")

set(classes
  ${_filters}/vtkPreIntegrationTable)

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
