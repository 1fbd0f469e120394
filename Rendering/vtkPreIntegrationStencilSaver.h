/**
 * @file    vtkPreIntegrationStencilSaver.h
 * @brief   Scoped savers of the GL state the mapper's draws change (private header),
 *          shared by its draws (one volume, vtkMultiVolume).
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

// Every piece of GL state a slab draw changes, saved on construction and restored on
// destruction (members are destroyed in reverse order): blending, depth, stencil (its
// function, operations and mask only when stencil is set), culling, scissor, colour mask,
// viewport and clear colour.
struct vtkPreIntegrationDrawStateSaver
{
  vtkPreIntegrationDrawStateSaver(vtkOpenGLState* state, bool stencil)
    : Blend(state, GL_BLEND)
    , DepthTest(state, GL_DEPTH_TEST)
    , StencilTest(state, GL_STENCIL_TEST)
    , Cull(state, GL_CULL_FACE)
    , ScissorTest(state, GL_SCISSOR_TEST)
    , BlendFunc(state)
    , DepthMask(state)
    , DepthFunc(state)
    , ColorMask(state)
    , Viewport(state)
    , Scissor(state)
    , ClearColor(state)
    , Stencil(state, stencil)
  {
  }
  vtkOpenGLState::ScopedglEnableDisable Blend, DepthTest, StencilTest, Cull, ScissorTest;
  vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunc;
  vtkOpenGLState::ScopedglDepthMask DepthMask;
  vtkOpenGLState::ScopedglDepthFunc DepthFunc;
  vtkOpenGLState::ScopedglColorMask ColorMask;
  vtkOpenGLState::ScopedglViewport Viewport;
  vtkOpenGLState::ScopedglScissor Scissor;
  vtkOpenGLState::ScopedglClearColor ClearColor;
  vtkPreIntegrationStencilSaver Stencil;
};

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationStencilSaver.h
