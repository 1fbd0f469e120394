# Python tests run with the system interpreter that has Debian's vtk, against the
# package in the build tree. (vtk_add_test_python would pass --enable-bt, which plain
# python rejects, and there is no VTK::vtkpython target on Debian.)
set(PREINTEGRATION_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" CACHE FILEPATH
  "Python used to run the Python tests")

# preint_add_python_test(<name> <script> [args...]): runs Testing/Python/<script>.
# Scripts get PREINTEGRATION_BASELINE_DIR and PREINTEGRATION_TEMP_DIR in the environment.
function (preint_add_python_test name script)
  add_test(NAME "PreIntegrationPython-${name}"
    COMMAND "${PREINTEGRATION_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${ARGN}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties("PreIntegrationPython-${name}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PREINTEGRATION_PYTHON_DESTINATION}:${CMAKE_CURRENT_SOURCE_DIR};PREINTEGRATION_BASELINE_DIR=${CMAKE_SOURCE_DIR}/Testing/Data/Baseline;PREINTEGRATION_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary"
    LABELS "PreIntegration;Python")
endfunction ()

preint_add_python_test(Import TestImport.py)
preint_add_python_test(TableAccuracy TestTableAccuracy.py)
preint_add_python_test(TableErrors TestTableErrors.py)
preint_add_python_test(TableMTime TestTableMTime.py)
