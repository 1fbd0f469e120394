# VTK PreIntegration: an external VTK module (pre-integrated 3D-texture slicing).
cmake_minimum_required(VERSION 3.12...3.27)
# Debian's VTK is built with MPI, whose CMake package needs C as well as C++.
project(PreIntegration VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
set(BUILD_SHARED_LIBS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(GNUInstallDirs)
include(CTest) # provides BUILD_TESTING (default ON)

option(PREINTEGRATION_WRAP_PYTHON "Build the Python package 'preintegration'" ON)
set(PREINTEGRATION_PYTHON_DESTINATION "lib/python3/dist-packages" CACHE STRING
  "Python package destination, relative to the build tree and the install prefix")

# The pyenv Python found first on PATH has no VTK; wrap against the system one.
if (PREINTEGRATION_WRAP_PYTHON AND NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter that has VTK")
endif ()

set(_preint_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc CommonSystem
  RenderingCore RenderingVolume RenderingOpenGL2 RenderingVolumeOpenGL2
  RenderingFreeType RenderingAnnotation InteractionStyle ImagingCore ImagingSources
  ImagingGeneral ImagingColor IOImage IOXML IOLegacy FiltersCore FiltersGeneral FiltersSources
  TestingCore TestingRendering)
if (PREINTEGRATION_WRAP_PYTHON)
  list(APPEND _preint_vtk_components Python WrappingPythonCore)
endif ()
# The OpenGL loader: VTK::glew and VTK::opengl up to 9.3, VTK::glad from 9.4 on (see
# Rendering/vtkPreIntegrationGL.h); whichever this VTK has (vtk.module's OPTIONAL_DEPENDS).
find_package(VTK 9.1 REQUIRED COMPONENTS ${_preint_vtk_components}
  OPTIONAL_COMPONENTS glew opengl glad)
if (NOT TARGET VTK::glad AND NOT TARGET VTK::glew)
  message(FATAL_ERROR "PreIntegration: VTK ${VTK_VERSION} has neither VTK::glad nor VTK::glew")
endif ()
message(STATUS "PreIntegration: building against VTK ${VTK_VERSION}")

# This VTK's Python package (VTK_PREFIX_PATH/VTK_PYTHONPATH, from VTK's CMake package), for
# the tests and preint-render; empty where the interpreter finds it already (Debian's VTK
# in /usr/lib/python3/dist-packages), a site-packages to add for a VTK built elsewhere
# (scripts/build-vtk.sh).
set(PREINTEGRATION_VTK_PYTHONPATH "")
if (PREINTEGRATION_WRAP_PYTHON AND VTK_PYTHONPATH)
  set(_preint_vtk_site "${VTK_PYTHONPATH}")
  if (NOT IS_ABSOLUTE "${_preint_vtk_site}")
    set(_preint_vtk_site "${VTK_PREFIX_PATH}/${_preint_vtk_site}")
  endif ()
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c
      "import os, sys; print(int(os.path.realpath(sys.argv[1]) in map(os.path.realpath, sys.path)))"
      "${_preint_vtk_site}"
    OUTPUT_VARIABLE _preint_vtk_site_known OUTPUT_STRIP_TRAILING_WHITESPACE)
  if (EXISTS "${_preint_vtk_site}/vtkmodules" AND NOT _preint_vtk_site_known STREQUAL "1")
    set(PREINTEGRATION_VTK_PYTHONPATH "${_preint_vtk_site}")
    message(STATUS "PreIntegration: VTK's Python package in ${PREINTEGRATION_VTK_PYTHONPATH}")
  endif ()
endif ()

# OpenImageIO backs vtkOIIOImageStackReader (2D image stacks). It is ON by default and a
# missing OIIO is a configure error, not a silent drop of the reader; configure with
# -DPREINTEGRATION_USE_OPENIMAGEIO=OFF to build the rest of the module without it.
option(PREINTEGRATION_USE_OPENIMAGEIO
  "Build vtkOIIOImageStackReader (needs OpenImageIO >= 2.2, Debian: libopenimageio-dev)" ON)
if (PREINTEGRATION_USE_OPENIMAGEIO)
  find_package(OpenImageIO 2.2 CONFIG QUIET)
  if (NOT OpenImageIO_FOUND)
    message(FATAL_ERROR
      "PreIntegration: OpenImageIO (>= 2.2) not found; it is needed by vtkOIIOImageStackReader. "
      "Install it (Debian: apt-get install libopenimageio-dev, or run scripts/install-deps.sh), "
      "point OpenImageIO_DIR at its CMake config, or configure with "
      "-DPREINTEGRATION_USE_OPENIMAGEIO=OFF to build without the image-stack reader.")
  endif ()
  # Debian 12's OpenImageIOTargets.cmake lists /usr/include/opencv4 as an include directory
  # even without OpenCV installed, which CMake rejects; keep only directories that exist.
  foreach (_preint_oiio_target IN ITEMS OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
    if (TARGET ${_preint_oiio_target})
      get_target_property(_preint_dirs ${_preint_oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
      if (_preint_dirs)
        set(_preint_existing)
        foreach (_preint_dir IN LISTS _preint_dirs)
          if (EXISTS "${_preint_dir}" OR _preint_dir MATCHES "\\$<")
            list(APPEND _preint_existing "${_preint_dir}")
          endif ()
        endforeach ()
        set_property(TARGET ${_preint_oiio_target}
          PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${_preint_existing}")
      endif ()
    endif ()
  endforeach ()
  message(STATUS "PreIntegration: image-stack reader on OpenImageIO ${OpenImageIO_VERSION}")
else ()
  message(STATUS "PreIntegration: PREINTEGRATION_USE_OPENIMAGEIO=OFF, vtkOIIOImageStackReader not built")
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed binaries find the module library (and the Python extension finds it
# from <prefix>/lib/python3/dist-packages/preintegration).
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../../../${CMAKE_INSTALL_LIBDIR}")
# ... and VTK's libraries where they are not in a system directory (a VTK built with
# scripts/build-vtk.sh): without it the installed library would not find them.
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# Baselines are plain PNGs kept in the source tree; ExternalData links them in place.
set(ExternalData_OBJECT_STORES "${CMAKE_BINARY_DIR}/ExternalData/Objects" CACHE STRING "")
set(ExternalData_BINARY_ROOT "${CMAKE_BINARY_DIR}/ExternalData")

# vtk_module_build adds the directory holding vtk.module as a subdirectory, so the
# module cannot be the project root: Module/vtk.module is a link to ./vtk.module and
# Module/CMakeLists.txt declares the library from Filters/ and Rendering/.
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Module/vtk.module"
  REQUEST_MODULES   PreIntegration::PreIntegration
  PROVIDES_MODULES  preint_modules
  ENABLE_TESTS      "${BUILD_TESTING}")

vtk_module_build(
  MODULES             ${preint_modules}
  INSTALL_EXPORT      PreIntegration
  PACKAGE             PreIntegration
  VERSION             "${PROJECT_VERSION}"
  # 0.x: the ABI may change with each minor version (and a bare "0" would be ignored).
  SOVERSION           "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/PreIntegration"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PreIntegration"
  LICENSE_DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/licenses/PreIntegration"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/PreIntegration"
  ENABLE_WRAPPING     ${PREINTEGRATION_WRAP_PYTHON}
  TEST_DIRECTORY_NAME "../Testing"
  TEST_DATA_TARGET    PreIntegrationData
  TEST_INPUT_DATA_DIRECTORY  "${CMAKE_CURRENT_SOURCE_DIR}/Testing"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_BINARY_DIR}/ExternalData/Testing"
  TEST_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")

if (PREINTEGRATION_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES             ${preint_modules}
    TARGET              PreIntegration::Python
    INSTALL_EXPORT      PreIntegrationPython
    PYTHON_PACKAGE      "preintegration"
    MODULE_DESTINATION  "${PREINTEGRATION_PYTHON_DESTINATION}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/PreIntegration"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF
    INSTALL_HEADERS     OFF)
  add_subdirectory(Module/Python)
  # preint-render, the command-line renderer (Python; needs the wrapped package).
  add_subdirectory(Examples/Python)
endif ()

add_subdirectory(Module/cmake)

# Benchmark executables (built, not tests; run by `make bench`).
add_subdirectory(Testing/Benchmarks)

if (BUILD_TESTING)
  # Materialises the DATA{} references (baseline PNGs) the tests registered.
  ExternalData_Add_Target(PreIntegrationData)
endif ()
