# C++ tests: one driver executable. NO_VALID tests do numeric checks only; the others
# also compare against Testing/Data/Baseline/<Test>.png.
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  NO_VALID
  TestPreIntegrationSampling.cxx
  TestPreIntegrationSlicer.cxx
  TestPreIntegrationTableSmoke.cxx
  TestPreIntegrationTableAccuracy.cxx
  TestPreIntegrationTableFrontWeighted.cxx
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

# vtkPreIntegratedVolumeMapper: regression images (both classification modes, with
# numeric checks) and numeric tests.
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  TestPreIntegratedVolumeMapper.cxx
  TestPreIntegratedVolumeMapperOpaque.cxx
  TestPreIntegratedVolumeMapperPostClassification.cxx
  )
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  NO_VALID
  TestPreIntegratedVolumeMapperAutoAdjust.cxx
  TestPreIntegratedVolumeMapperBadInput.cxx
  TestPreIntegratedVolumeMapperClipping.cxx
  TestPreIntegratedVolumeMapperConvergence.cxx
  TestPreIntegratedVolumeMapperEmptySpace.cxx
  TestPreIntegratedVolumeMapperEquivalences.cxx
  TestPreIntegratedVolumeMapperGeometry.cxx
  TestPreIntegratedVolumeMapperMemory.cxx
  TestPreIntegratedVolumeMapperMultiVolume.cxx
  TestPreIntegratedVolumeMapperWindowLifetime.cxx
  TestPreIntegratedVolumeMapperResources.cxx
  TestPreIntegratedVolumeMapperReuse.cxx
  TestPreIntegratedVolumeMapperTermination.cxx
  TestPreIntegratedVolumeMapperTypes.cxx
  TestPreIntegratedVolumeMapperUploads.cxx
  )

# Blend modes (maximum, minimum, average, additive intensity, isosurface) and cropping
# region flags against VTK's ray caster (numeric); the maximum-intensity and isosurface
# regression images (the isosurface also against an analytic sphere).
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  NO_VALID
  TestPreIntegratedVolumeMapperBlendModes.cxx
  TestPreIntegratedVolumeMapperCropping.cxx
  )
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  TestPreIntegratedVolumeMapperIsoSurface.cxx
  TestPreIntegratedVolumeMapperMIP.cxx
  )

# Shading and gradient opacity (issue 9): regression images of both modes, shaded, with
# numeric checks; the gradient texture's lifetime, the light sets and gradient opacity;
# the shaded isosurface (numeric: an analytic sphere and VTK's ray caster).
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  TestPreIntegratedVolumeMapperShaded.cxx
  TestPreIntegratedVolumeMapperShadedPostClassification.cxx
  )
vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
  NO_VALID
  TestPreIntegratedVolumeMapperIsoSurfaceShaded.cxx
  TestPreIntegratedVolumeMapperShadingResources.cxx
  )

# vtkOIIOImageStackReader (built with PREINTEGRATION_USE_OPENIMAGEIO).
if (PREINTEGRATION_USE_OPENIMAGEIO)
  vtk_add_test_cxx(vtkPreIntegrationCxxTests tests
    NO_VALID
    TestOIIOImageStackReader.cxx
    TestOIIOImageStackReaderCT.cxx
    )
endif ()

# llvmpipe raises floating-point exceptions that the default driver would trap.
vtk_test_cxx_executable(vtkPreIntegrationCxxTests tests
  RENDERING_FACTORY
  DISABLE_FLOATING_POINT_EXCEPTIONS)

if (PREINTEGRATION_USE_OPENIMAGEIO)
  # Real CT data (not in a user's clone): skipped with exit code 77 when absent. The data
  # directory is $PREINTEGRATION_DATA_DIR, else <repo>/../shared/data.
  set_tests_properties(PreIntegration::PreIntegrationCxx-TestOIIOImageStackReaderCT PROPERTIES
    SKIP_RETURN_CODE 77
    ENVIRONMENT "PREINTEGRATION_REPO_DIR=${CMAKE_SOURCE_DIR}")
endif ()
