# Installs the build tree into a temporary prefix, builds Examples/Cxx against the
# *installed* package and runs it, and imports the installed Python package.
add_test(NAME PreIntegration-InstallTree
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "-DWORK_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/InstallTree"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DC_COMPILER=${CMAKE_C_COMPILER}"
    "-DPYTHON=${Python3_EXECUTABLE}"
    "-DPYTHON_DESTINATION=${PREINTEGRATION_PYTHON_DESTINATION}"
    "-DWITH_PYTHON=${PREINTEGRATION_WRAP_PYTHON}"
    "-DVTK_DIR=${VTK_DIR}"
    "-DVTK_PYTHONPATH=${PREINTEGRATION_VTK_PYTHONPATH}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/TestInstallTree.cmake")
set_tests_properties(PreIntegration-InstallTree PROPERTIES
  LABELS "PreIntegration;Install"
  RESOURCE_LOCK PreIntegrationInstall # cmake --install of the same build tree
  TIMEOUT 300)
