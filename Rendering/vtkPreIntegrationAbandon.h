// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkPreIntegrationAbandon.h
 * @brief Keeps GL wrappers whose context is gone, so that they are never destroyed.
 *
 * VTK's vtkOpenGLBufferObject, vtkOpenGLVertexArrayObject and vtkOpenGLFramebufferObject
 * delete their GL names, when destroyed, in whatever context is current (the framebuffer
 * object even through a raw pointer to its window). Once their own context is gone those
 * names may belong to another window's objects, which the deletion would destroy (seen:
 * another mapper's frames came out black). Objects that could not be released in their
 * own context are handed here instead: a deliberate, small leak.
 *
 * Knows nothing of what the wrappers were used for.
 */
#ifndef vtkPreIntegrationAbandon_h
#define vtkPreIntegrationAbandon_h

#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <vector>

inline void vtkPreIntegrationAbandon(vtkObject* object)
{
  // Never freed (static destruction would run the deletions at exit).
  static auto* kept = new std::vector<vtkSmartPointer<vtkObject>>();
  if (object)
  {
    kept->push_back(object);
  }
}

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationAbandon.h
