// vtkPreIntegrationMultiVolumeBricks: a vtkMultiVolume port in bricks, one entry per brick
// (the plan, the entries, each entry's texture frame). CPU only.
#include "vtkPreIntegrationMultiVolumeBricks.h"

#include "vtkMatrix4x4.h"
#include "vtkTextureObject.h" // (vtkPreIntegrationVolumeBricks' inline getters)
#include "vtkPreIntegrationFrame.h"
#include "vtkPreIntegrationVolumeBricks.h"

#include <algorithm>

//------------------------------------------------------------------------------
int vtkPreIntegrationMultiVolumeBricks::Plan(const Port& p, int maxAxis, int texelBytes,
  vtkPreIntegrationVolumeBricks& bricks, std::vector<long long>& key, bool& changed,
  std::string& error)
{
  const std::vector<long long> now = { p.TextureSize[0], p.TextureSize[1], p.TextureSize[2],
    p.Extent[0], p.Extent[2], p.Extent[4], p.Cells ? 1 : 0, maxAxis, texelBytes };
  changed = now != key;
  if (!changed)
  {
    return std::max(1, bricks.GetNumberOfBricks());
  }
  key = now;
  // (only the axis limit cuts a port: every brick stays resident)
  const int count = bricks.Plan(InputInfo(p), maxAxis, VTK_ID_MAX, texelBytes, error);
  if (count == 0)
  {
    key.clear(); // (planned again next time)
  }
  return count;
}

//------------------------------------------------------------------------------
vtkPreIntegrationInputInfo vtkPreIntegrationMultiVolumeBricks::InputInfo(const Port& p)
{
  vtkPreIntegrationInputInfo info;
  info.Image = p.Image;
  info.Scalars = p.Scalars;
  info.Cells = p.Cells;
  std::copy(p.Extent, p.Extent + 6, info.Extent);
  std::copy(p.TextureSize, p.TextureSize + 3, info.TextureSize);
  info.Property = p.Property;
  info.BlendMode = 0; // composite
  return info;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolumeBricks::Expand(const Port& p, int count,
  const vtkPreIntegrationVolumeBricks& bricks, std::vector<Port>& out)
{
  if (count <= 1)
  {
    out.push_back(p);
    out.back().Brick = -1;
    return;
  }
  for (int b = 0; b < count; ++b)
  {
    Port part = p;
    part.Brick = b;
    bricks.GetBrickTexels(b, part.BrickTexels);
    bricks.GetBrickOwned(b, part.BrickOwned);
    out.push_back(part);
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolumeBricks::TexelCount(const Port& p, int size[3])
{
  for (int k = 0; k < 3; ++k)
  {
    size[k] = p.Brick < 0 ? p.TextureSize[k] : p.BrickTexels[2 * k + 1] - p.BrickTexels[2 * k] + 1;
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationMultiVolumeBricks::TextureFrame(
  const Port& p, vtkMatrix4x4* indexToTex, float lo[3], float hi[3])
{
  indexToTex->Identity();
  int size[3];
  TexelCount(p, size);
  double boxLo[3], boxHi[3], offset[3];
  vtkPreIntegrationMultiVolume::IndexBox(p, boxLo, boxHi, offset);
  for (int k = 0; k < 3; ++k)
  {
    // A brick's texture starts at its first texel t0 and owns [o0, o1] of a cut axis.
    const int e0 = p.Extent[2 * k];
    const double t0 = p.Brick < 0 ? 0.0 : p.BrickTexels[2 * k];
    if (p.Brick >= 0 && p.Extent[2 * k + 1] > e0)
    {
      boxLo[k] = e0 + p.BrickOwned[2 * k];
      boxHi[k] = e0 + p.BrickOwned[2 * k + 1];
    }
    const double n = size[k];
    indexToTex->SetElement(k, k, 1.0 / n);
    indexToTex->SetElement(k, 3, (offset[k] - e0 - t0) / n);
    lo[k] = static_cast<float>((boxLo[k] - e0 + offset[k] - t0) / n);
    hi[k] = static_cast<float>((boxHi[k] - e0 + offset[k] - t0) / n);
  }
}
