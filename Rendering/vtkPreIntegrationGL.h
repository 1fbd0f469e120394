// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkPreIntegrationGL.h
 * @brief The OpenGL API header of whichever VTK the module is built against.
 *
 * VTK up to 9.3 loads OpenGL with GLEW (`vtk_glew.h`, modules VTK::glew and VTK::opengl);
 * 9.4 removed GLEW for glad (`vtk_glad.h`, module VTK::glad). Both declare the core GL
 * functions and enums the module calls, so the sources include this header and stay the
 * same on either. Knows nothing of the mapper.
 */
#ifndef vtkPreIntegrationGL_h
#define vtkPreIntegrationGL_h

#include "vtkVersionMacros.h"

#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#include "vtk_glad.h" // IWYU pragma: export
#else
#include "vtk_glew.h" // IWYU pragma: export
#endif

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationGL.h
