# Pure-Python part of the 'preintegration' package, next to the wrapped extension.
set(_preint_py_files
  preintegration/__init__.py
  preintegration/reference/__init__.py
  preintegration/reference/camera.py
  preintegration/reference/gradients.py
  preintegration/reference/harness.py
  preintegration/reference/images.py
  preintegration/reference/integrate.py
  preintegration/reference/scenes.py
  preintegration/reference/shaded.py
  preintegration/reference/shaded_scenes.py
  preintegration/reference/shading.py
  preintegration/reference/transfer.py
  preintegration/reference/volumes.py)
# A build tree configured before reference/ became a package still holds the old
# single-file module next to it: remove it so that only the package is found.
file(REMOVE "${CMAKE_BINARY_DIR}/${PREINTEGRATION_PYTHON_DESTINATION}/preintegration/reference.py")
foreach (_f IN LISTS _preint_py_files)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/${_f}"
    "${CMAKE_BINARY_DIR}/${PREINTEGRATION_PYTHON_DESTINATION}/${_f}" COPYONLY)
  get_filename_component(_d "${_f}" DIRECTORY)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/${_f}"
    DESTINATION "${PREINTEGRATION_PYTHON_DESTINATION}/${_d}"
    COMPONENT python)
endforeach ()

# PYTHONPATH=build/python works in the build tree.
if (NOT EXISTS "${CMAKE_BINARY_DIR}/python")
  file(CREATE_LINK "${PREINTEGRATION_PYTHON_DESTINATION}" "${CMAKE_BINARY_DIR}/python" SYMBOLIC)
endif ()
