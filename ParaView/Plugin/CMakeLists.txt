# The plugin: the module PreIntegration::PreIntegration from its own vtk.module and
# Module/CMakeLists.txt (linked statically, so that it is not a second
# libvtkPreIntegration.so beside the VTK 9.1 build's), and the ParaView classes in PV/.
set(PREINTEGRATION_FORCE_STATIC ON) # read by Module/CMakeLists.txt
paraview_add_plugin(PreIntegrationPV
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "0.1"
  MODULES PreIntegration::PreIntegration PreIntegration::PVPreIntegration
  MODULE_FILES
    "${PREINTEGRATION_SOURCE_DIR}/Module/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/PV/vtk.module"
  XML_DOCUMENTATION OFF)
