# Tests of PreIntegration::PreIntegration (added by vtk_module_build).
add_subdirectory(Cxx)
if (PREINTEGRATION_WRAP_PYTHON)
  add_subdirectory(Python)
  # The ParaView plugin's tests (ParaView/Testing; skipped where ParaView is not set up).
  # The plugin is built against ParaView 5.11's own VTK, not this one: its tests belong to
  # the build against Debian's VTK 9.1 (make test), not to one against another VTK.
  if (VTK_VERSION VERSION_LESS 9.2)
    add_subdirectory("${CMAKE_SOURCE_DIR}/ParaView/Testing" "${CMAKE_CURRENT_BINARY_DIR}/ParaView")
  else ()
    message(STATUS "PreIntegration: the ParaView tests are not registered with VTK "
      "${VTK_VERSION} (the plugin builds against ParaView's VTK; make test runs them)")
  endif ()
endif ()
add_subdirectory(Install)

# The documentation's links and images (README.md, docs/*.md, RESULTS.md) resolve, anchors
# included, and no absolute path of a build machine appears (scripts/check-docs.py).
# Standard library only: any Python 3 runs it.
if (Python3_EXECUTABLE)
  set(_preint_python "${Python3_EXECUTABLE}")
else ()
  set(_preint_python /usr/bin/python3)
endif ()
add_test(NAME PreIntegration-DocsLinks
  COMMAND "${_preint_python}" "${CMAKE_SOURCE_DIR}/scripts/check-docs.py"
          "${CMAKE_SOURCE_DIR}" --build-dir "${CMAKE_BINARY_DIR}")
set_tests_properties(PreIntegration-DocsLinks PROPERTIES LABELS "PreIntegration;Docs")

# The contributor's size rules (docs/contributing.md): no file over 800 lines, no function
# over 150, a header comment in each file of Filters/, Rendering/, Module/, Examples/,
# ParaView/.
add_test(NAME PreIntegration-SourceLimits
  COMMAND "${_preint_python}" "${CMAKE_SOURCE_DIR}/scripts/check-source-limits.py"
    "${CMAKE_SOURCE_DIR}")
add_test(NAME PreIntegration-SourceLimitsChecker
  COMMAND "${_preint_python}" "${CMAKE_CURRENT_SOURCE_DIR}/Source/TestSourceLimitsChecker.py")
set_tests_properties(PreIntegration-SourceLimits PreIntegration-SourceLimitsChecker
  PROPERTIES LABELS "PreIntegration;Source")
