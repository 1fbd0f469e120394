/**
 * @file    vtkPreIntegrationStencilSaver.h
 * @brief   A scoped saver of the GL stencil state (private header), shared by the
 *          mapper's draws (one volume, vtkMultiVolume).
 */
#ifndef vtkPreIntegrationStencilSaver_h
#define vtkPreIntegrationStencilSaver_h

#include "vtkOpenGLState.h"
#include "vtkPreIntegrationGL.h"

// Saves the stencil function, operations and write mask, restores them on destruction
// (vtkOpenGLState has no scoped saver for them).
class vtkPreIntegrationStencilSaver
{
public:
  vtkPreIntegrationStencilSaver(vtkOpenGLState* state, bool active)
    : State(active ? state : nullptr)
  {
    if (this->State)
    {
      glGetIntegerv(GL_STENCIL_FUNC, &this->Values[0]);
      glGetIntegerv(GL_STENCIL_REF, &this->Values[1]);
      glGetIntegerv(GL_STENCIL_VALUE_MASK, &this->Values[2]);
      glGetIntegerv(GL_STENCIL_FAIL, &this->Values[3]);
      glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &this->Values[4]);
      glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &this->Values[5]);
      glGetIntegerv(GL_STENCIL_WRITEMASK, &this->Values[6]);
    }
  }
  ~vtkPreIntegrationStencilSaver()
  {
    if (this->State)
    {
      const GLint* v = this->Values;
      this->State->vtkglStencilFunc(v[0], v[1], static_cast<unsigned int>(v[2]));
      this->State->vtkglStencilOp(v[3], v[4], v[5]);
      this->State->vtkglStencilMask(static_cast<unsigned int>(v[6]));
    }
  }

private:
  vtkOpenGLState* State;
  GLint Values[7] = { 0, 0, 0, 0, 0, 0, 0 };
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationStencilSaver.h
