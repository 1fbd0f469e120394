# Benchmarks: built with the project, never run by ctest (see run.py / `make bench`).
add_executable(PreIntegrationTableBenchmark PreIntegrationTableBenchmark.cxx)
target_link_libraries(PreIntegrationTableBenchmark PRIVATE PreIntegration::PreIntegration)

# The smoke test of `make bench`: run.py --quick (tiny scenes, output under the build).
if (BUILD_TESTING AND PREINTEGRATION_WRAP_PYTHON)
  set(_preint_vtk_pythonpath "")
  if (PREINTEGRATION_VTK_PYTHONPATH)
    set(_preint_vtk_pythonpath ":${PREINTEGRATION_VTK_PYTHONPATH}")
  endif ()
  add_test(NAME PreIntegrationBenchmark-Quick
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.py" "${CMAKE_BINARY_DIR}")
  set_tests_properties(PreIntegrationBenchmark-Quick PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PREINTEGRATION_PYTHON_DESTINATION}${_preint_vtk_pythonpath}"
    LABELS "Benchmark" TIMEOUT 120 RUN_SERIAL TRUE)
endif ()
