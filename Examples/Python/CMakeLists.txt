# preint-render, the command-line renderer: the preint_render package goes next to the
# preintegration package (build tree and install), the launcher into bin/ of both.
set(_preint_render_files
  __init__.py __main__.py cli.py inputs.py messages.py output.py progress.py render.py
  transfer.py)
foreach (_f IN LISTS _preint_render_files)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/preint_render/${_f}"
    "${CMAKE_BINARY_DIR}/${PREINTEGRATION_PYTHON_DESTINATION}/preint_render/${_f}" COPYONLY)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/preint_render/${_f}"
    DESTINATION "${PREINTEGRATION_PYTHON_DESTINATION}/preint_render"
    COMPONENT python)
endforeach ()

# The launcher finds the packages relative to itself: bin/ -> the Python destination.
file(RELATIVE_PATH PREINT_RENDER_PYTHON_DIR_FROM_BIN
  "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${PREINTEGRATION_PYTHON_DESTINATION}")
set(PREINT_RENDER_PYTHON "${Python3_EXECUTABLE}")
configure_file(preint-render.in "${CMAKE_CURRENT_BINARY_DIR}/preint-render" @ONLY)
file(COPY "${CMAKE_CURRENT_BINARY_DIR}/preint-render"
  DESTINATION "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}"
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                   WORLD_READ WORLD_EXECUTE)
install(PROGRAMS "${CMAKE_CURRENT_BINARY_DIR}/preint-render"
  DESTINATION "${CMAKE_INSTALL_BINDIR}"
  COMPONENT runtime)
