// vtkPreIntegrationMultiVolumeSpace: the sub-box of a vtkMultiVolume's visible bricks.
// CPU only: the ports' bricks and matrices, no GL.
#include "vtkPreIntegrationMultiVolumeSpace.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <set>

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolumeSpace::Update(
  const std::vector<vtkPreIntegrationMultiVolume::Port>& ports)
{
  std::set<int> present;
  for (const auto& p : ports)
  {
    if (p.Brick > 0)
    {
      continue; // (a port in bricks: its first entry stands for it)
    }
    present.insert(p.Index);
    Entry& e = this->Ports[p.Index];
    if (e.Array != p.Scalars || p.Scalars->GetMTime() != e.Time)
    {
      e.Bricks.Build(p.Scalars, p.TextureSize, p.Cells);
      e.Array = p.Scalars;
      e.Time = p.Scalars->GetMTime();
      e.SurfaceChanged = true;
    }
  }
  for (auto it = this->Ports.begin(); it != this->Ports.end();)
  {
    it = present.count(it->first) ? std::next(it) : this->Ports.erase(it);
  }
}

//------------------------------------------------------------------------------
vtkPreIntegrationMultiVolumeSpace::Result vtkPreIntegrationMultiVolumeSpace::VisibleBox(
  const std::vector<vtkPreIntegrationMultiVolume::Port>& ports, vtkMatrix4x4* unionTexToWorld,
  double margin, double lo[3], double hi[3], double& skipped)
{
  vtkNew<vtkMatrix4x4> worldToTex;
  vtkMatrix4x4::Invert(unionTexToWorld, worldToTex);
  bool any = false;
  double bricks = 0.0, invisible = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = VTK_DOUBLE_MAX;
    hi[k] = -VTK_DOUBLE_MAX;
  }
  for (const auto& p : ports)
  {
    if (p.Brick > 0)
    {
      continue;
    }
    auto it = this->Ports.find(p.Index);
    if (it == this->Ports.end())
    {
      return NoSkipping; // (Update not called for it)
    }
    vtkPreIntegrationBricks& b = it->second.Bricks;
    // The table's bin (512 entries over the data's range), as the single volume's
    // classification takes it: a brick next to an opacity is visible.
    double range[2];
    p.Scalars->GetRange(range, 0);
    const double visible = b.Classify(p.Property->GetScalarOpacity(0), (range[1] - range[0]) / 255.0);
    it->second.SurfaceChanged = b.TakeChanged() || it->second.SurfaceChanged;
    bricks += b.GetNumberOfBricks();
    invisible += (1.0 - visible) * b.GetNumberOfBricks();
    double vb[6];
    if (!b.GetVisibleBounds(vb))
    {
      continue;
    }
    // The visible bricks' index box (relative to the extent's start), grown by margin
    // (in this port's voxels), to world, to the union box's texture coordinates.
    vtkNew<vtkMatrix4x4> indexToWorld, indexToTex;
    vtkPreIntegrationMultiVolume::IndexToWorld(p, indexToWorld);
    vtkMatrix4x4::Multiply4x4(worldToTex, indexToWorld, indexToTex);
    double boxLo[3], boxHi[3];
    for (int k = 0; k < 3; ++k)
    {
      const double col[3] = { indexToWorld->GetElement(0, k), indexToWorld->GetElement(1, k),
        indexToWorld->GetElement(2, k) };
      const double len = vtkMath::Norm(col);
      const double grow = len > 0.0 ? margin / len + 1.0 : 1.0;
      boxLo[k] = p.Extent[2 * k] + vb[2 * k] - grow;
      boxHi[k] = p.Extent[2 * k] + vb[2 * k + 1] + grow;
    }
    for (int c = 0; c < 8; ++c)
    {
      double q[4] = { 0.0, 0.0, 0.0, 1.0 };
      for (int k = 0; k < 3; ++k)
      {
        q[k] = (c >> k) & 1 ? boxHi[k] : boxLo[k];
      }
      double t[4];
      indexToTex->MultiplyPoint(q, t);
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], t[k] / t[3]);
        hi[k] = std::max(hi[k], t[k] / t[3]);
      }
    }
    any = true;
  }
  skipped = bricks > 0.0 ? invisible / bricks : 0.0;
  if (!any)
  {
    return Nothing;
  }
  double kept = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    lo[k] = std::max(lo[k], 0.0);
    hi[k] = std::min(hi[k], 1.0);
    if (!(hi[k] > lo[k]))
    {
      return Nothing; // (the visible bricks lie outside the union box: not expected)
    }
    kept *= hi[k] - lo[k];
  }
  // As the single volume: skipping where the box leaves out enough, or where enough of the
  // bricks are invisible (scattered: the per-pixel ray bounds may leave them out).
  if (!(kept < 0.85) && !(skipped > 0.15))
  {
    skipped = 0.0; // (as the single volume reports: nothing left out)
    return NoSkipping;
  }
  return Skip;
}

//------------------------------------------------------------------------------
const vtkPreIntegrationBricks* vtkPreIntegrationMultiVolumeSpace::GetBricks(int port) const
{
  auto it = this->Ports.find(port);
  return it == this->Ports.end() ? nullptr : &it->second.Bricks;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationMultiVolumeSpace::TakeSurfaceChanged(int port)
{
  auto it = this->Ports.find(port);
  if (it == this->Ports.end())
  {
    return true;
  }
  const bool changed = it->second.SurfaceChanged;
  it->second.SurfaceChanged = false;
  return changed;
}

//------------------------------------------------------------------------------
double vtkPreIntegrationMultiVolumeSpace::RayBoundSaving(
  const std::vector<vtkPreIntegrationMultiVolume::Port>& ports, vtkMatrix4x4* unionTexToWorld,
  vtkMatrix4x4* unionTexToEye) const
{
  // The view direction in each port's index coordinates: the eye's z axis taken back
  // through its index -> eye matrix (as the single volume's).
  vtkNew<vtkMatrix4x4> worldToTex, worldToEye;
  vtkMatrix4x4::Invert(unionTexToWorld, worldToTex);
  vtkMatrix4x4::Multiply4x4(unionTexToEye, worldToTex, worldToEye);
  double saving = 0.0;
  for (const auto& p : ports)
  {
    auto it = this->Ports.find(p.Index);
    if (p.Brick > 0 || it == this->Ports.end())
    {
      continue;
    }
    vtkNew<vtkMatrix4x4> indexToWorld, indexToEye, eyeToIndex;
    vtkPreIntegrationMultiVolume::IndexToWorld(p, indexToWorld);
    vtkMatrix4x4::Multiply4x4(worldToEye, indexToWorld, indexToEye);
    vtkMatrix4x4::Invert(indexToEye, eyeToIndex);
    const double dir[3] = { eyeToIndex->GetElement(0, 2), eyeToIndex->GetElement(1, 2),
      eyeToIndex->GetElement(2, 2) };
    saving = std::max(saving, it->second.Bricks.GetRayBoundSaving(dir));
  }
  return saving;
}
