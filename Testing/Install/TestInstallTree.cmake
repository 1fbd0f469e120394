# ctest script: cmake --install, then a consumer built against the installed tree.
cmake_minimum_required(VERSION 3.12)

function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (rc)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif ()
  message(STATUS "${what}: ok")
  set(run_output "${out}" PARENT_SCOPE)
endfunction ()

set(prefix "${WORK_DIR}/prefix")
set(consumer "${WORK_DIR}/consumer")
file(REMOVE_RECURSE "${WORK_DIR}")

run("cmake --install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
foreach (f include/PreIntegration/vtkPreIntegrationTable.h
           lib/cmake/PreIntegration/PreIntegrationConfig.cmake)
  if (NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif ()
endforeach ()

# Only the prefix may provide PreIntegration: no hint to the build tree.
run("configure Examples/Cxx against the prefix" "${CMAKE_COMMAND}"
  -S "${SOURCE_DIR}/Examples/Cxx" -B "${consumer}" -G "${GENERATOR}"
  "-DCMAKE_BUILD_TYPE=Release" "-DCMAKE_PREFIX_PATH=${prefix}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" "-DCMAKE_C_COMPILER=${C_COMPILER}"
  "-DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON")
file(STRINGS "${consumer}/CMakeCache.txt" found REGEX "^PreIntegration_DIR:")
if (NOT found MATCHES "${prefix}")
  message(FATAL_ERROR "PreIntegration was not found in the prefix: ${found}")
endif ()
# ... and it finds the VTK the module was built against by itself (no VTK_DIR given).
file(STRINGS "${consumer}/CMakeCache.txt" found REGEX "^VTK_DIR:")
string(REGEX REPLACE "^VTK_DIR:[A-Z]+=" "" found "${found}")
get_filename_component(found "${found}" REALPATH)
get_filename_component(want "${VTK_DIR}" REALPATH)
if (NOT found STREQUAL want)
  message(FATAL_ERROR "the consumer found VTK in ${found}, not the module's ${want}")
endif ()
run("build the consumer" "${CMAKE_COMMAND}" --build "${consumer}")
run("run the consumer" "${consumer}/PreIntegrationTableExample")
message("${run_output}")
if (NOT run_output MATCHES "\nok\n")
  message(FATAL_ERROR "the consumer did not report ok")
endif ()
find_program(LDD ldd)
if (LDD)
  run("ldd" "${LDD}" "${consumer}/PreIntegrationTableExample")
  if (NOT run_output MATCHES "${prefix}/lib[^ ]*/libvtkPreIntegration")
    message(FATAL_ERROR "the consumer does not use the installed library:\n${run_output}")
  endif ()
endif ()

if (WITH_PYTHON)
  # A VTK outside the interpreter's path (scripts/build-vtk.sh) is added after the prefix.
  set(vtk_pythonpath "")
  if (VTK_PYTHONPATH)
    set(vtk_pythonpath ":${VTK_PYTHONPATH}")
  endif ()
  run("import the installed Python package" "${CMAKE_COMMAND}" -E env
    "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}${vtk_pythonpath}" "${PYTHON}" -c
    "import os, sys, vtk, preintegration\nfrom preintegration import vtkPreIntegrationTable\nassert os.path.realpath(preintegration.__file__).startswith(os.path.realpath(sys.argv[1])), preintegration.__file__\nt = vtkPreIntegrationTable()\np = vtk.vtkVolumeProperty()\nt.SetVolumeProperty(p)\nt.Update()\nassert t.GetOutput().GetDimensions() == (256, 256, 1)\nfrom preintegration import reference\nassert os.path.realpath(reference.__file__).startswith(os.path.realpath(sys.argv[1])), reference.__file__\nassert reference.psnr(reference.to_uint8([[[0.5, 0.5, 0.5]]]), [[[0.5, 0.5, 0.5]]]) > 40\nprint('installed package', preintegration.__file__)"
    "${prefix}")
  message("${run_output}")
endif ()
