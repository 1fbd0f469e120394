# Tests of PreIntegration::PreIntegration (added by vtk_module_build).
add_subdirectory(Cxx)
if (PREINTEGRATION_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
add_subdirectory(Install)

# The documentation's links and images (README.md, docs/*.md, RESULTS.md) resolve, anchors
# included, and no absolute path of a build machine appears (scripts/check-docs.py).
# Standard library only: any Python 3 runs it.
if (Python3_EXECUTABLE)
  set(_preint_docs_python "${Python3_EXECUTABLE}")
else ()
  set(_preint_docs_python /usr/bin/python3)
endif ()
add_test(NAME PreIntegration-DocsLinks
  COMMAND "${_preint_docs_python}" "${CMAKE_SOURCE_DIR}/scripts/check-docs.py"
          "${CMAKE_SOURCE_DIR}" --build-dir "${CMAKE_BINARY_DIR}")
set_tests_properties(PreIntegration-DocsLinks PROPERTIES LABELS "PreIntegration;Docs")
