# C++ tests: one driver executable. NO_VALID tests do numeric checks only; the others
# also compare against Testing/Data/Baseline/<Test>.png.
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  NO_VALID
  TestPreIntegrationTableSmoke.cxx
  TestPreIntegrationTableAccuracy.cxx
  TestPreIntegrationTableMethods.cxx
  TestPreIntegrationTableVTKCrossCheck.cxx
  TestPreIntegrationTableMTime.cxx
  TestPreIntegrationTableErrors.cxx
  TestPreIntegrationTableInput.cxx
  )

# Regression-image tests (baseline Testing/Data/Baseline/<Test>.png).
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  TestPreIntegrationTableImage.cxx
  )

# llvmpipe raises floating-point exceptions that the default driver would trap.
vtk_test_cxx_executable(vtkPreIntegrationCxxTests tests
  RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)
