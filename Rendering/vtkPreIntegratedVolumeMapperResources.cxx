// vtkPreIntegratedVolumeMapper's GL resources: which window holds its GL objects, their
// release in that window's context (ReleaseGraphicsResources, the window's DeleteEvent),
// forgetting them when that context is gone, the context's extensions and graphics
// memory, and the graphics memory report (per volume brick too). Knows nothing of what
// the objects are drawn with or for.
#include "vtkPreIntegratedVolumeMapperInternals.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPreIntegrationGL.h"

#include <algorithm>
#include <string>

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::Attach(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win)
{
  if (this->Window == win)
  {
    return;
  }
  if (this->Window)
  {
    // Moved to another window: free everything in the old context first.
    self->ReleaseGraphicsResources(this->Window);
    win->MakeCurrent();
  }
  else if (this->HasGLObjects)
  {
    this->Drop(); // the window died without releasing us (its DeleteEvent unobserved)
  }
  this->WindowObserver = nullptr; // it went with the old window
  this->Window = win;
  this->HasGLObjects = true;
  this->Watch(self, win);
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::Release(vtkWindow* w)
{
  this->Volume.ReleaseGraphicsResources(w);
  this->Bricks.ReleaseGraphicsResources(w);
  this->Depth.ReleaseGraphicsResources(w);
  this->Accumulation.ReleaseGraphicsResources(w);
  this->Blend.ReleaseGraphicsResources(w);
  this->Tables.ReleaseGraphicsResources(w);
  this->ComponentTables.ReleaseGraphicsResources(w);
  this->Mask.ReleaseGraphicsResources(w);
  this->LabelMap.ReleaseGraphicsResources(w);
  this->Slabs.Release(w);
  this->Shading.ReleaseGraphicsResources(w);
  this->EmptySpace.Release();
  this->Multi.Release(w);
  this->MultiSpace.Clear();
  this->MultiBounds.Release();
  this->Sampling.Clear(); // (it holds the uploaded scalars for its lazy reads)
  this->FramebufferFetch = -1;
  this->StencilExport = -1;
  this->Termination = -1;
  this->UploadedArray = nullptr;
  this->AutomaticMaxBytes = 0;
  this->HasGLObjects = false;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::ReleaseSingleVolume(vtkWindow* w)
{
  this->Volume.ReleaseGraphicsResources(w);
  this->Bricks.ReleaseGraphicsResources(w);
  this->Blend.ReleaseGraphicsResources(w);
  this->Tables.ReleaseGraphicsResources(w);
  this->ComponentTables.ReleaseGraphicsResources(w);
  this->Mask.ReleaseGraphicsResources(w);
  this->LabelMap.ReleaseGraphicsResources(w);
  this->Shading.ReleaseGraphicsResources(w);
  this->EmptySpace.Release();
  this->UploadedArray = nullptr;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::Drop()
{
  // Their window's context is gone (and their names with it, which by now may be another
  // window's). The wrappers that would delete names in the current context anyway are
  // kept forever (vtkPreIntegrationAbandon).
  this->Volume.Drop();
  this->Bricks.Drop();
  this->Tables.Drop();
  this->ComponentTables.Drop();
  this->Mask.Drop();
  this->LabelMap.Drop();
  this->Depth.Drop();
  this->Accumulation.Drop();
  this->Blend.Drop();
  this->Slabs.Drop();
  this->Shading.Drop();
  this->EmptySpace.Drop();
  this->Multi.Drop();
  this->MultiSpace.Clear();
  this->MultiBounds.Drop();
  this->Sampling.Clear();
  this->FramebufferFetch = -1;
  this->StencilExport = -1;
  this->Termination = -1;
  this->UploadedArray = nullptr;
  this->AutomaticMaxBytes = 0;
  this->HasGLObjects = false;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::Watch(
  vtkPreIntegratedVolumeMapper* self, vtkOpenGLRenderWindow* win)
{
  // The window our GL objects live in is watched: when it is about to be deleted (its
  // context still alive) they are released there, even if this mapper is not in any of
  // its renderers any more (vtkRenderWindow::Finalize releases only the props it holds).
  this->WindowObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->WindowObserver->SetClientData(self);
  this->WindowObserver->SetCallback(
    [](vtkObject* caller, unsigned long, void* clientData, void*)
    {
      static_cast<vtkPreIntegratedVolumeMapper*>(clientData)->ReleaseGraphicsResources(
        static_cast<vtkWindow*>(caller));
    });
  this->WindowObserverTag = win->AddObserver(vtkCommand::DeleteEvent, this->WindowObserver);
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::Unwatch()
{
  if (this->Window && this->WindowObserver)
  {
    this->Window->RemoveObserver(this->WindowObserverTag);
  }
  this->WindowObserver = nullptr;
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::vtkInternals::QueryExtensions()
{
  bool fetch = false, location = false, stencil = false, early = false;
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i)
  {
    const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i));
    const std::string name = e ? e : "";
    fetch = fetch || name == "GL_EXT_shader_framebuffer_fetch";
    location = location || name == "GL_ARB_explicit_attrib_location";
    stencil = stencil || name == "GL_ARB_shader_stencil_export";
    early = early || name == "GL_ARB_shader_image_load_store";
  }
  this->FramebufferFetch = fetch && location ? 1 : 0;
  this->StencilExport = stencil && early ? 1 : 0;
  // The masks read the target by framebuffer fetch, or else as a texture after a barrier
  // (glTextureBarrier: OpenGL 4.5 or GL_ARB_texture_barrier; glTextureBarrierNV).
  this->Termination =
    early && (this->FramebufferFetch == 1 || glTextureBarrier || glTextureBarrierNV) ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::vtkInternals::QueryGraphicsMemory()
{
  // The budget of one volume texture when MaximumGraphicsMemory is 0: half the dedicated
  // video memory (GL_NVX_gpu_memory_info) or half the free texture memory
  // (GL_ATI_meminfo) the context reports, else DefaultGraphicsMemory (512 MiB; Mesa's
  // llvmpipe reports neither and refuses a texture over 1 GiB).
  if (this->AutomaticMaxBytes > 0)
  {
    return this->AutomaticMaxBytes;
  }
  bool nvx = false, ati = false;
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i)
  {
    const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, i));
    const std::string name = e ? e : "";
    nvx = nvx || name == "GL_NVX_gpu_memory_info";
    ati = ati || name == "GL_ATI_meminfo";
  }
  GLint kb[4] = { 0, 0, 0, 0 };
  if (nvx)
  {
    glGetIntegerv(0x9047, kb); // GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX
  }
  else if (ati)
  {
    glGetIntegerv(0x87FC, kb); // GL_TEXTURE_FREE_MEMORY_ATI
  }
  while (glGetError() != GL_NO_ERROR)
  {
  }
  this->ReportedVideoMemory = static_cast<vtkIdType>(std::max(kb[0], 0)) * 1024;
  this->AutomaticMaxBytes = kb[0] > 0 ? this->ReportedVideoMemory / 2
                                      : vtkPreIntegratedVolumeMapper::DefaultGraphicsMemory;
  return this->AutomaticMaxBytes;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::vtkInternals::ResidentBudget(
  vtkPreIntegratedVolumeMapper* self)
{
  // VTK's meaning: MaxMemoryInBytes of texture memory, of which MaxMemoryFraction may
  // hold the volume; unset, the card's size. A context that reports none (llvmpipe,
  // whose textures are system memory) sets no limit.
  this->QueryGraphicsMemory();
  const vtkIdType bytes =
    self->MaxMemoryInBytes > 0 ? self->MaxMemoryInBytes : this->ReportedVideoMemory;
  return static_cast<vtkIdType>(static_cast<double>(bytes) * self->MaxMemoryFraction);
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::SupportsFramebufferFetch()
{
  if (this->FramebufferFetch < 0)
  {
    this->QueryExtensions();
  }
  return this->FramebufferFetch == 1;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::SupportsBounds()
{
  if (this->StencilExport < 0)
  {
    this->QueryExtensions();
  }
  return this->StencilExport == 1;
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::vtkInternals::SupportsTermination()
{
  if (this->Termination < 0)
  {
    this->QueryExtensions();
  }
  return this->Termination == 1;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::vtkInternals::GetOtherMemorySize() const
{
  const vtkIdType buffers =
    static_cast<vtkIdType>(this->Slabs.GetMemorySize() + this->EmptySpace.GetMemorySize() +
      this->MultiBounds.GetMemorySize());
  return this->Accumulation.GetMemorySize() + this->Depth.GetMemorySize() + buffers +
    this->Blend.GetMemorySize() + this->Shading.GetTableMemorySize() +
    this->Mask.GetMemorySize() + this->LabelMap.GetMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::GetVolumeTextureMemorySize()
{
  return this->Internals->Volume.GetMemorySize() + this->Internals->Bricks.GetMemorySize() +
    this->Internals->Multi.GetVolumeMemorySize();
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::GetNumberOfVolumeBricks()
{
  const vtkInternals& in = *this->Internals;
  return in.IsBricked() ? in.Bricks.GetNumberOfBricks() : (in.Volume.GetMemorySize() > 0 ? 1 : 0);
}

//------------------------------------------------------------------------------
bool vtkPreIntegratedVolumeMapper::GetVolumeBrickExtent(int i, int extent[6])
{
  const vtkInternals& in = *this->Internals;
  if (i < 0 || i >= this->GetNumberOfVolumeBricks())
  {
    return false;
  }
  if (in.IsBricked())
  {
    in.Bricks.GetBrickExtent(i, extent);
  }
  else
  {
    // One texture: its texels (the points, or the cells, of the extent uploaded).
    for (int k = 0; k < 3; ++k)
    {
      extent[2 * k] = in.UploadedExtent[2 * k];
      extent[2 * k + 1] = in.UploadedExtent[2 * k] + in.UploadedSize[k] - 1;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::GetVolumeBrickMemorySize(int i)
{
  const vtkInternals& in = *this->Internals;
  if (i < 0 || i >= this->GetNumberOfVolumeBricks())
  {
    return 0;
  }
  return in.IsBricked() ? in.Bricks.GetBrickMemorySize(i) : in.Volume.GetMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::GetTableTextureMemorySize()
{
  return this->Internals->Tables.GetMemorySize() +
    this->Internals->ComponentTables.GetMemorySize() + this->Internals->Multi.GetTableMemorySize();
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::GetGradientTextureMemorySize()
{
  return this->Internals->Shading.GetGradientMemorySize() +
    this->Internals->Bricks.GetGradientMemorySize() +
    this->Internals->Multi.GetGradientMemorySize();
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::GetGradientTextureUploadCount()
{
  return this->Internals->Shading.GetGradientUploadCount() +
    this->Internals->Bricks.GetGradientUploadCount();
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::SetMaximumShaderPrograms(int n)
{
  if (std::max(n, 1) != this->Internals->Slabs.GetShaders().GetCapacity())
  {
    this->Internals->Slabs.GetShaders().SetCapacity(n); // (released at the next render)
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::GetMaximumShaderPrograms()
{
  return this->Internals->Slabs.GetShaders().GetCapacity();
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::GetNumberOfShaderPrograms()
{
  return this->Internals->Slabs.GetShaders().GetNumberOfPrograms();
}

//------------------------------------------------------------------------------
int vtkPreIntegratedVolumeMapper::GetShaderProgramCompileCount()
{
  return this->Internals->Slabs.GetShaders().GetCompileCount();
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegratedVolumeMapper::GetOtherGraphicsMemorySize()
{
  return this->Internals->GetOtherMemorySize();
}

//------------------------------------------------------------------------------
void vtkPreIntegratedVolumeMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkInternals& in = *this->Internals;
  vtkOpenGLRenderWindow* glWin = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!glWin || (in.Window && glWin != in.Window))
  {
    return; // our objects live in another window: deleting them here would hit its names
  }
  glWin->MakeCurrent();
  if (glWin->IsCurrent())
  {
    // The shader programs belong to the window's shader cache, which frees them.
    in.Release(window);
  }
  else if (in.HasGLObjects)
  {
    in.Drop(); // the context is already gone (Finalize without us)
  }
  in.Unwatch();
  in.Window = nullptr;
}
