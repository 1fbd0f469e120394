# The PreIntegration::PreIntegration module. Sources live by job in Filters/
# (algorithms, no OpenGL) and Rendering/ (the mapper and its GLSL).
set(_filters "${CMAKE_CURRENT_SOURCE_DIR}/../Filters")
set(_rendering "${CMAKE_CURRENT_SOURCE_DIR}/../Rendering")

set(classes
  ${_filters}/vtkPreIntegrationTable
  ${_rendering}/vtkPreIntegratedVolumeMapper
  ${_rendering}/vtkPreIntegrationComponentRanges)
if (PREINTEGRATION_USE_OPENIMAGEIO) # option and find_package in the top-level CMakeLists.txt
  list(APPEND classes ${_filters}/vtkOIIOImageStackReader)
endif ()

set(private_classes
  ${_rendering}/vtkPreIntegrationAccumulationBuffer
  ${_rendering}/vtkPreIntegrationBlendModes
  ${_rendering}/vtkPreIntegrationBricks
  ${_rendering}/vtkPreIntegrationComponents
  ${_rendering}/vtkPreIntegrationComponentTables
  ${_rendering}/vtkPreIntegrationDepthCopy
  ${_rendering}/vtkPreIntegrationEmptySpace
  ${_rendering}/vtkPreIntegrationGradientTexture
  ${_rendering}/vtkPreIntegrationLabelMap
  ${_rendering}/vtkPreIntegrationMask
  ${_rendering}/vtkPreIntegrationMultiVolume
  ${_rendering}/vtkPreIntegrationMultiVolumeSpace
  ${_rendering}/vtkPreIntegrationMultiVolumeChannels
  ${_rendering}/vtkPreIntegrationMultiVolumeBricks
  ${_rendering}/vtkPreIntegrationMultiVolumeBounds
  ${_rendering}/vtkPreIntegrationSampling
  ${_rendering}/vtkPreIntegrationShaderPrograms
  ${_rendering}/vtkPreIntegrationShading
  ${_rendering}/vtkPreIntegrationSlabPasses
  ${_rendering}/vtkPreIntegrationSlabShaders
  ${_rendering}/vtkPreIntegrationSlicer
  ${_rendering}/vtkPreIntegrationTableTextures
  ${_rendering}/vtkPreIntegrationVolumeBricks
  ${_rendering}/vtkPreIntegrationVolumeTexture)
set(sources
  # The table math, by job (see vtkPreIntegrationTableInternals.h).
  ${_filters}/vtkPreIntegrationTableBruteForce.cxx
  ${_filters}/vtkPreIntegrationTableExact.cxx
  ${_filters}/vtkPreIntegrationTableExactModel.cxx
  ${_filters}/vtkPreIntegrationTableIntegralFunctions.cxx
  ${_filters}/vtkPreIntegrationTableIntegrators.cxx
  ${_filters}/vtkPreIntegrationTableSampling.cxx
  # The mapper's vtkInternals, by job (see vtkPreIntegratedVolumeMapperInternals.h).
  ${_rendering}/vtkPreIntegratedVolumeMapperCompatibility.cxx
  ${_rendering}/vtkPreIntegratedVolumeMapperDraw.cxx
  ${_rendering}/vtkPreIntegratedVolumeMapperFrame.cxx
  ${_rendering}/vtkPreIntegratedVolumeMapperMultiVolume.cxx
  ${_rendering}/vtkPreIntegratedVolumeMapperResources.cxx
  ${_rendering}/vtkPreIntegratedVolumeMapperSampling.cxx
  # vtkPreIntegrationMultiVolume's shader text.
  ${_rendering}/vtkPreIntegrationMultiVolumeShader.cxx
  # vtkPreIntegrationVolumeTexture's multi-component upload.
  ${_rendering}/vtkPreIntegrationVolumeTextureComponents.cxx
  # vtkPreIntegrationVolumeBricks' residency and streaming.
  ${_rendering}/vtkPreIntegrationVolumeBricksStreaming.cxx)
set(private_headers
  ${_filters}/vtkPreIntegrationTableExactModel.h
  ${_filters}/vtkPreIntegrationTableIntegrators.h
  ${_filters}/vtkPreIntegrationTableInternals.h
  ${_rendering}/vtkPreIntegratedVolumeMapperInternals.h
  ${_rendering}/vtkPreIntegrationAbandon.h
  ${_rendering}/vtkPreIntegrationGL.h
  ${_rendering}/vtkPreIntegrationFrame.h
  ${_rendering}/vtkPreIntegrationStencilSaver.h)

if (PREINTEGRATION_USE_OPENIMAGEIO)
  # The reader's jobs: finding the files, probing their headers, reading the slices.
  list(APPEND private_classes
    ${_filters}/vtkOIIOImageStackFiles
    ${_filters}/vtkOIIOImageStackProbe
    ${_filters}/vtkOIIOImageStackSlices)
  list(APPEND private_headers
    ${_filters}/vtkOIIOImageStackInternals.h)
endif ()

# The mapper's GLSL (Rendering/shaders/, as VTK's Rendering/VolumeOpenGL2/shaders/),
# compiled into the library as C strings. The slab passes' fragment
# shader is a common part (vtkPreIntegratedVolumeMapperFS) and the pieces each variant
# adds, composed by vtkPreIntegrationSlabShaders when the shader is built.
foreach (_shader IN ITEMS
    vtkPreIntegratedVolumeMapperVS vtkPreIntegratedVolumeMapperFS
    vtkPreIntegrationPreIntegratedFS vtkPreIntegrationPreIntegratedSlabFS
    vtkPreIntegrationPostClassificationFS vtkPreIntegrationClipPlanesFS
    vtkPreIntegrationEarlyTestsFS vtkPreIntegrationExitPassFS
    vtkPreIntegrationCompositeFS vtkPreIntegrationBoundsVS vtkPreIntegrationBoundsFS
    # Early ray termination's mask of opaque pixels (vtkPreIntegrationAccumulationBuffer).
    vtkPreIntegrationTerminationFS
    # Blend modes and cropping regions (vtkPreIntegrationBlendModes, the CROPPING pieces).
    vtkPreIntegrationBlendFS vtkPreIntegrationBlendSlabFS vtkPreIntegrationBlendResolveFS
    vtkPreIntegrationBlendComponentsFS vtkPreIntegrationBlendComponentsSlabFS
    vtkPreIntegrationBlendDependentFS
    vtkPreIntegrationCroppingFS vtkPreIntegrationCroppingLoopFS vtkPreIntegrationCroppingEndFS
    # Shading and gradient opacity (only the shaded variants get them).
    vtkPreIntegrationShadingFS vtkPreIntegrationPostClassificationShadedFS
    vtkPreIntegrationPreIntegratedShadedFS
    # Independent components mixed in the slabs (vtkPreIntegrationComponents).
    vtkPreIntegrationComponentsFS vtkPreIntegrationComponentsSlabFS
    # Dependent components, LA and RGBA (vtkPreIntegrationComponents).
    vtkPreIntegrationDependentFS
    # Several channels lit, each with its gradient and material (vtkPreIntegrationShading).
    vtkPreIntegrationComponentsShadedFS vtkPreIntegrationDependentShadedFS
    # A vtkMultiVolume's ports in one pass (vtkPreIntegrationMultiVolume).
    vtkPreIntegrationMultiVolumeFS vtkPreIntegrationMultiVolumeSlabFS)
  vtk_encode_string(
    INPUT         "${_rendering}/shaders/${_shader}.glsl"
    HEADER_OUTPUT _shader_header
    SOURCE_OUTPUT _shader_source)
  list(APPEND sources "${_shader_source}")
  list(APPEND private_headers "${_shader_header}")
endforeach ()

# The ParaView plugin (ParaView/) links the module statically into its one .so, so that it
# is not a second libvtkPreIntegration.so (VTK 9.2) beside the VTK 9.1 build's.
set(_preint_static)
if (PREINTEGRATION_FORCE_STATIC)
  set(_preint_static FORCE_STATIC)
endif ()
vtk_module_add_module(PreIntegration::PreIntegration ${_preint_static}
  CLASSES         ${classes}
  SOURCES         ${sources}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(PreIntegration::PreIntegration
  PUBLIC "$<BUILD_INTERFACE:${_filters}>" "$<BUILD_INTERFACE:${_rendering}>")

if (PREINTEGRATION_USE_OPENIMAGEIO)
  # Private: OIIO types stay out of the public headers. Not PRIVATE in find_package terms,
  # so the installed package config finds OpenImageIO for consumers, which some platforms'
  # linkers need for a shared library's private shared dependencies.
  vtk_module_find_package(PACKAGE OpenImageIO VERSION 2.2 CONFIG_MODE)
  vtk_module_link(PreIntegration::PreIntegration PRIVATE OpenImageIO::OpenImageIO)
endif ()
