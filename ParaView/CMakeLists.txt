# The ParaView plugin PreIntegrationPV: a second, optional build of the module's own sources
# (Module/vtk.module, Filters/, Rendering/) against ParaView 5.11 and its bundled VTK 9.2,
# plus the ParaView classes in Plugin/PV. Configure it through ParaView/pv-run (the
# python3-paraview files ParaView's CMake config checks for live in a private directory;
# docs/paraview.md), or simply `make paraview-plugin`.
cmake_minimum_required(VERSION 3.12...3.27)
project(PreIntegrationParaView VERSION 0.1.0 LANGUAGES C CXX) # C: ParaView's MPI config

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

get_filename_component(PREINTEGRATION_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)

# ParaView's VTK::Python target names Python3::Module: find Python first, and the system
# one (the pyenv python3 first on PATH is not ParaView's).
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "ParaView's Python")
endif ()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development)
# RemotingViews only: a bare find_package(ParaView) wants Qt, HDF5, GDAL... -dev packages.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
message(STATUS "PreIntegrationPV: building against ParaView ${ParaView_VERSION}")

include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")

# The image-stack reader needs OpenImageIO (as in the main build, with the same fix of
# Debian's include directories).
find_package(OpenImageIO 2.2 CONFIG REQUIRED)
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
set(PREINTEGRATION_USE_OPENIMAGEIO ON)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  plugins
  REQUIRES_MODULES  required_modules)

# Installed beside ParaView's own plugins' layout: <prefix>/lib/paraview-5.11/plugins/<name>.
set(PREINTEGRATION_PLUGIN_SUBDIR "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  CACHE STRING "Plugin directory below the library directory")
paraview_plugin_build(
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PREINTEGRATION_PLUGIN_SUBDIR}"
  PLUGINS              ${plugins})
