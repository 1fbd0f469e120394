# Tests of PreIntegration::PreIntegration (added by vtk_module_build).
add_subdirectory(Cxx)
if (PREINTEGRATION_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
add_subdirectory(Install)
