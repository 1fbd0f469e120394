# The ParaView plugin's tests (label ParaView), registered in the VTK 9.1 build: each is a
# script of this build's Python that drives ParaView through ParaView/pv-run. They need
# the plugin built in PREINTEGRATION_PARAVIEW_BUILD_DIR (make paraview-plugin; make test
# builds it where ParaView can be installed) and exit 77 (skipped, with the reason) where
# it is not.
set(PREINTEGRATION_PARAVIEW_BUILD_DIR "${CMAKE_BINARY_DIR}/paraview" CACHE PATH
  "The ParaView plugin's build tree (make paraview-plugin)")

function (preint_add_paraview_test name script)
  add_test(NAME "PreIntegrationParaView-${name}"
    COMMAND "${PREINTEGRATION_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${ARGN}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties("PreIntegrationParaView-${name}" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${PREINTEGRATION_PYTHON_DESTINATION}:${CMAKE_CURRENT_SOURCE_DIR};PREINTEGRATION_TEMP_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary;PREINTEGRATION_PV_BUILD=${PREINTEGRATION_PARAVIEW_BUILD_DIR}"
    LABELS "PreIntegration;ParaView"
    SKIP_RETURN_CODE 77
    TIMEOUT 600)
endfunction ()

# pvbatch, serial, against the float64 reference (ct: skipped without ../shared/data).
preint_add_paraview_test(Serial-phantom TestPVSerial.py phantom)
preint_add_paraview_test(Serial-ct TestPVSerial.py ct)
# mpirun -np 2 and 4 pvbatch against serial; the ranks' tables.
foreach (_ranks IN ITEMS 2 4)
  preint_add_paraview_test(Parallel-np${_ranks} TestPVParallel.py ${_ranks})
  set_tests_properties(PreIntegrationParaView-Parallel-np${_ranks} PROPERTIES PROCESSORS 2)
endforeach ()
# A 3-component array by the colour map's vector mode (Magnitude, Component), serial
# against the reference and np 2 against serial.
preint_add_paraview_test(Vectors TestPVVectors.py 2)
set_tests_properties(PreIntegrationParaView-Vectors PROPERTIES PROCESSORS 2)
# The "PreIntegration Table" filter against vtkPreIntegrationTable, serial and 2 ranks.
preint_add_paraview_test(Table-serial TestPVTable.py 1)
preint_add_paraview_test(Table-np2 TestPVTable.py 2)
set_tests_properties(PreIntegrationParaView-Table-np2 PROPERTIES PROCESSORS 2)
# pvpython connected to mpirun -np 2 pvserver.
preint_add_paraview_test(ClientServer TestPVClientServer.py)
set_tests_properties(PreIntegrationParaView-ClientServer PROPERTIES PROCESSORS 2)
# The image-stack reader proxy; the GUI (paraview under Xvfb).
preint_add_paraview_test(Reader TestPVReader.py)
preint_add_paraview_test(GUI TestPVGUI.py)
# Dependent components (RGBA with Map Scalars off, LA and RGBA with Multi Components
# Mapping): serial against our mapper in VTK, np 2 against serial (global ranges).
preint_add_paraview_test(Components TestPVComponents.py 2)
set_tests_properties(PreIntegrationParaView-Components PROPERTIES PROCESSORS 2)
