# Tests of PreIntegration::PreIntegration (added by vtk_module_build).
add_subdirectory(Cxx)
if (PREINTEGRATION_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
add_subdirectory(Install)

# The contributor's size rules (docs/contributing.md): no file over 800 lines, no function
# over 150, a header comment in each file of Filters/, Rendering/, Module/, Examples/.
if (NOT Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif ()
add_test(NAME PreIntegration-SourceLimits
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/scripts/check-source-limits.py"
    "${CMAKE_SOURCE_DIR}")
add_test(NAME PreIntegration-SourceLimitsChecker
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Source/TestSourceLimitsChecker.py")
set_tests_properties(PreIntegration-SourceLimits PreIntegration-SourceLimitsChecker
  PROPERTIES LABELS "PreIntegration;Source")
