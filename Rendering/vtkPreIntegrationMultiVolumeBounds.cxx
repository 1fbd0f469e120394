// vtkPreIntegrationMultiVolumeBounds: the per-pixel ray bounds over every vtkMultiVolume
// port's visible bricks (their surfaces, drawn by vtkPreIntegrationEmptySpace's passes).
#include "vtkPreIntegrationMultiVolumeBounds.h"

#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPreIntegrationAbandon.h"
#include "vtkPreIntegrationEmptySpace.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkPreIntegrationMultiVolumeSpace.h"
#include "vtkVolume.h"

#include <set>

//------------------------------------------------------------------------------
vtkPreIntegrationMultiVolumeBounds::vtkPreIntegrationMultiVolumeBounds() = default;

//------------------------------------------------------------------------------
vtkPreIntegrationMultiVolumeBounds::~vtkPreIntegrationMultiVolumeBounds() = default;

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolumeBounds::Draw(vtkObject* owner, vtkOpenGLRenderWindow* win,
  const vtkPreIntegrationFrame& frame,
  const std::vector<vtkPreIntegrationMultiVolume::Port>& ports,
  vtkPreIntegrationMultiVolumeSpace& space, vtkMatrix4x4* unionTexToWorld,
  const std::vector<std::array<int, 3>>& planes, double zTop, bool nearBound, bool farBound)
{
  this->GroupSize = vtkPreIntegrationEmptySpace::GroupSizeFor(planes);
  // world -> eye from the union frame (its index space is the union box's texture space).
  vtkNew<vtkMatrix4x4> worldToTex, worldToEye;
  vtkMatrix4x4::Invert(unionTexToWorld, worldToTex);
  vtkMatrix4x4::Multiply4x4(frame.IndexToEye, worldToTex, worldToEye);
  std::vector<vtkPreIntegrationEmptySpace::Surface> surfaces;
  std::set<int> present;
  for (const auto& p : ports)
  {
    const vtkPreIntegrationBricks* bricks = space.GetBricks(p.Index);
    if (p.Brick > 0 || !bricks)
    {
      continue; // (a port in bricks: its first entry stands for it)
    }
    present.insert(p.Index);
    Entry& e = this->Ports[p.Index];
    if (!e.VBO)
    {
      e.VBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
      e.VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    }
    if (space.TakeSurfaceChanged(p.Index) || !e.Uploaded)
    {
      int e0[3];
      bool thin[3];
      double lo[3], hi[3], offset[3];
      vtkPreIntegrationMultiVolume::IndexBox(p, lo, hi, offset);
      for (int k = 0; k < 3; ++k)
      {
        e0[k] = p.Extent[2 * k];
        thin[k] = p.Extent[2 * k + 1] == p.Extent[2 * k];
      }
      e.Vertices.clear();
      bricks->BuildSurface(e0, thin, lo, hi, e.Vertices);
      e.Uploaded = e.Vertices.empty() ||
        e.VBO->Upload(e.Vertices, vtkOpenGLBufferObject::ArrayBuffer);
      if (!e.Uploaded)
      {
        vtkErrorWithObjectMacro(owner, "Could not upload the empty-space geometry.");
        return false;
      }
    }
    vtkPreIntegrationEmptySpace::Surface s;
    s.VBO = e.VBO;
    s.VAO = e.VAO;
    s.Program = &e.Program;
    s.Count = static_cast<int>(e.Vertices.size() / 3);
    vtkNew<vtkMatrix4x4> indexToWorld, indexToEye;
    vtkPreIntegrationMultiVolume::IndexToWorld(p, indexToWorld);
    vtkMatrix4x4::Multiply4x4(worldToEye, indexToWorld, indexToEye);
    vtkPreIntegrationToColumnMajor(indexToEye, s.IndexToEye);
    surfaces.push_back(s);
  }
  for (auto it = this->Ports.begin(); it != this->Ports.end();)
  {
    if (present.count(it->first))
    {
      ++it;
      continue;
    }
    it->second.VBO->ReleaseGraphicsResources(); // (the port left: memory stays bounded)
    it->second.VAO->ReleaseGraphicsResources();
    it = this->Ports.erase(it);
  }
  return vtkPreIntegrationEmptySpace::DrawSurfaces(owner, win, frame, surfaces.data(),
    static_cast<int>(surfaces.size()), zTop, this->GroupSize, nearBound, farBound);
}

//------------------------------------------------------------------------------
size_t vtkPreIntegrationMultiVolumeBounds::GetMemorySize() const
{
  size_t bytes = 0;
  for (const auto& it : this->Ports)
  {
    bytes += it.second.Uploaded ? sizeof(float) * it.second.Vertices.size() : 0;
  }
  return bytes;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolumeBounds::Release()
{
  for (auto& it : this->Ports)
  {
    it.second.VBO->ReleaseGraphicsResources();
    it.second.VAO->ReleaseGraphicsResources();
  }
  this->Ports.clear();
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolumeBounds::Drop()
{
  for (auto& it : this->Ports)
  {
    vtkPreIntegrationAbandon(it.second.VBO);
    vtkPreIntegrationAbandon(it.second.VAO);
  }
  this->Ports.clear();
}
