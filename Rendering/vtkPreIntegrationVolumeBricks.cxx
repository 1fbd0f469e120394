// vtkPreIntegrationVolumeBricks: the plan of a volume's bricks (per-axis texture limit,
// memory budget, ghost texels), their upload as one texture each, their front-to-back
// order for a frame and the frame of each brick (which are resident, and streaming:
// vtkPreIntegrationVolumeBricksStreaming.cxx). Knows nothing of the vtkVolumeProperty,
// of the passes that draw a brick, nor of the window's lifetime.
#include "vtkPreIntegrationVolumeBricks.h"

#include "vtkDataArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPreIntegrationComponentRanges.h"
#include "vtkPreIntegrationFrame.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <sstream>

namespace
{
// Texels beyond a brick's box on each inner side: trilinear interpolation needs one; a
// slab whose front lies in the brick reads its samples up to a slab further (7 voxels of
// points, 6.5 of cells: see Continuous; slabs of 8 samples at 2 per voxel, 4 voxels
// along the view axis, seen up to 55 degrees off it).
constexpr int Ghosts = 8;

// The texels [t[0], t[1]] x ... of scalars (size texels per axis, x fastest) as a new array.
// The texels t of scalars (size[3] tuples): component 0, or every component with all.
vtkSmartPointer<vtkDataArray> CopyTexels(
  vtkDataArray* scalars, const int size[3], const int t[6], bool all = false)
{
  const vtkIdType nx = t[1] - t[0] + 1, ny = t[3] - t[2] + 1, nz = t[5] - t[4] + 1;
  const int nc = all ? scalars->GetNumberOfComponents() : 1;
  vtkSmartPointer<vtkDataArray> sub;
  sub.TakeReference(vtkDataArray::CreateDataArray(scalars->GetDataType()));
  sub->SetNumberOfComponents(nc);
  sub->SetNumberOfTuples(nx * ny * nz);
  const vtkIdType sx = size[0], sxy = static_cast<vtkIdType>(size[0]) * size[1];
  // (memcpy of whole tuples: component 0 alone only from a one-component array)
  const bool plain =
    scalars->HasStandardMemoryLayout() && nc == scalars->GetNumberOfComponents();
  const size_t bytes = static_cast<size_t>(scalars->GetDataTypeSize()) * nc;
  char* out = static_cast<char*>(sub->GetVoidPointer(0));
  vtkIdType at = 0;
  for (vtkIdType z = 0; z < nz; ++z)
  {
    for (vtkIdType y = 0; y < ny; ++y)
    {
      const vtkIdType from = (t[4] + z) * sxy + (t[2] + y) * sx + t[0];
      if (plain)
      {
        std::memcpy(out + at * bytes,
          static_cast<const char*>(scalars->GetVoidPointer(0)) + from * bytes, nx * bytes);
      }
      else
      {
        for (vtkIdType x = 0; x < nx; ++x)
        {
          for (int c = 0; c < nc; ++c)
          {
            sub->SetComponent(at + x, c, scalars->GetComponent(from + x, c));
          }
        }
      }
      at += nx;
    }
  }
  return sub;
}
}

vtkPreIntegrationVolumeBricks::vtkPreIntegrationVolumeBricks() = default;

vtkPreIntegrationVolumeBricks::~vtkPreIntegrationVolumeBricks() = default;

//------------------------------------------------------------------------------
int vtkPreIntegrationVolumeBricks::TexelBytes(int vtkType, bool promote8Bit)
{
  switch (vtkType)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
      return promote8Bit ? 2 : 1;
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
      return 2;
    default:
      return 4; // float, or converted to float
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationVolumeBricks::Piece(
  int axis, int piece, int n, int owned[2], int texels[2]) const
{
  const long long L = this->Intervals[axis];
  if (L == 0)
  {
    owned[0] = owned[1] = 0; // one sample thick: never cut
    texels[0] = texels[1] = 0;
    return;
  }
  owned[0] = static_cast<int>(piece * L / n);
  owned[1] = static_cast<int>((piece + 1) * L / n);
  // Points: texel i is point i; cells: texel i is the cell between points i and i + 1.
  const int last = this->Size[axis] - 1;
  texels[0] = std::max(0, owned[0] - Ghosts);
  texels[1] = std::min(last, (this->Cells ? owned[1] - 1 : owned[1]) + Ghosts);
}

//------------------------------------------------------------------------------
int vtkPreIntegrationVolumeBricks::Plan(const vtkPreIntegrationInputInfo& info, int maxAxis,
  vtkIdType maxBytes, int texelBytes, std::string& error)
{
  this->Bricks.clear();
  this->TexelSize = texelBytes;
  this->Cells = info.Cells;
  std::copy(info.Extent, info.Extent + 6, this->Extent);
  for (int k = 0; k < 3; ++k)
  {
    this->Size[k] = info.TextureSize[k];
    const bool thick = info.Extent[2 * k + 1] > info.Extent[2 * k];
    this->Intervals[k] = thick ? (info.Cells ? this->Size[k] : this->Size[k] - 1) : 0;
  }
  // The largest brick's texels along an axis cut into n pieces.
  auto largest = [this](int k, int n)
  {
    int most = 0;
    for (int j = 0; j < n; ++j)
    {
      int owned[2], texels[2];
      this->Piece(k, j, n, owned, texels);
      most = std::max(most, texels[1] - texels[0] + 1);
    }
    return most;
  };
  auto splittable = [this](int k, int n)
  { return this->Intervals[k] / (n + 1) >= MinimumBrickIntervals; };
  int n[3] = { 1, 1, 1 };
  for (;;)
  {
    const int d[3] = { largest(0, n[0]), largest(1, n[1]), largest(2, n[2]) };
    const double bytes = static_cast<double>(d[0]) * d[1] * d[2] * texelBytes;
    int axis = -1;
    for (int k = 0; k < 3; ++k)
    {
      axis = d[k] > maxAxis && (axis < 0 || d[k] > d[axis]) ? k : axis;
    }
    if (axis < 0 && bytes <= static_cast<double>(maxBytes))
    {
      break;
    }
    std::ostringstream why;
    if (axis >= 0 && !splittable(axis, n[axis]))
    {
      why << "the volume (" << this->Size[0] << " x " << this->Size[1] << " x " << this->Size[2]
          << " texels) cannot be cut into bricks of at most " << maxAxis
          << " texels per axis (GL_MAX_3D_TEXTURE_SIZE or MaximumBrickSize) with at least "
          << MinimumBrickIntervals << " voxels per brick and axis";
    }
    if (axis < 0)
    {
      for (int k = 0; k < 3; ++k) // over the budget: cut the axis of the largest extent
      {
        axis = splittable(k, n[k]) && (axis < 0 || d[k] > d[axis]) ? k : axis;
      }
    }
    if (why.str().empty() && axis < 0)
    {
      why << "MaximumGraphicsMemory (" << maxBytes
          << " bytes per texture) is too small for one brick of the volume: the smallest "
             "brick takes "
          << static_cast<vtkIdType>(bytes) << " bytes";
    }
    if (why.str().empty() && n[0] * n[1] * n[2] / n[axis] * (n[axis] + 1) > MaximumBricks)
    {
      why << "the volume would need more than " << MaximumBricks
          << " bricks (raise MaximumGraphicsMemory)";
    }
    if (!why.str().empty())
    {
      error = why.str();
      return 0;
    }
    ++n[axis];
  }
  std::copy(n, n + 3, this->Pieces);
  for (int z = 0; z < n[2]; ++z)
  {
    for (int y = 0; y < n[1]; ++y)
    {
      for (int x = 0; x < n[0]; ++x)
      {
        Brick b;
        const int g[3] = { x, y, z };
        for (int k = 0; k < 3; ++k)
        {
          b.Grid[k] = g[k];
          this->Piece(k, g[k], n[k], b.Owned + 2 * k, b.Texels + 2 * k);
        }
        this->Bricks.push_back(b);
      }
    }
  }
  return static_cast<int>(this->Bricks.size());
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::Upload(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, bool promote8Bit, std::string& error, bool& converted)
{
  this->ChannelCount = 0;
  this->Promote = promote8Bit;
  return this->UploadAll(window, scalars, error, converted);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::UploadChannels(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const int* components, int n, bool rgba,
  const vtkPreIntegrationComponentRanges* fixed, std::string& error)
{
  this->ChannelCount = rgba ? 4 : std::max(2, std::min(n, 4));
  this->ChannelRGBA = rgba;
  for (int k = 0; k < this->ChannelCount; ++k)
  {
    this->ChannelComponents[k] = rgba ? k : components[k];
  }
  // Every brick over the whole volume's ranges (the data's, or those fixed).
  this->WholeRanges = vtkSmartPointer<vtkPreIntegrationComponentRanges>::New();
  for (int c = 0; c < scalars->GetNumberOfComponents(); ++c)
  {
    double r[2];
    if (fixed)
    {
      fixed->GetEffectiveRange(scalars, c, r);
    }
    else
    {
      scalars->GetFiniteRange(r, c);
    }
    this->WholeRanges->SetRange(c, r[0], r[1]);
  }
  bool converted = false;
  return this->UploadAll(window, scalars, error, converted);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::UploadAll(
  vtkOpenGLRenderWindow* window, vtkDataArray* scalars, std::string& error, bool& converted)
{
  converted = false;
  this->Textures.clear();
  this->Gradients.clear(); // (made again for the new textures)
  this->GradientArray = nullptr;
  this->LastUse.assign(this->Bricks.size(), 0);
  this->Range[0] = VTK_DOUBLE_MAX;
  this->Range[1] = -VTK_DOUBLE_MAX;
  for (size_t i = 0; i < this->Bricks.size(); ++i)
  {
    this->Textures.emplace_back(new vtkPreIntegrationVolumeTexture);
    // Streaming: the earlier bricks make room (each is uploaded once here, for the range).
    this->Evict(window, static_cast<int>(i), this->TextureBytes(static_cast<int>(i)));
    bool conv = false;
    if (!this->UploadBrick(window, static_cast<int>(i), scalars, error, conv))
    {
      this->ReleaseGraphicsResources(window);
      error += " (brick " + std::to_string(i) + ")";
      return false;
    }
    converted = conv;
    const vtkPreIntegrationVolumeTexture* texture = this->Textures[i].get();
    // The union of the bricks' ranges is the volume's (every texel is in a brick; with
    // channels, each brick's is the whole volume's already).
    this->Range[0] = std::min(this->Range[0], texture->GetScalarRange()[0]);
    this->Range[1] = std::max(this->Range[1], texture->GetScalarRange()[1]);
    this->ValueScale = texture->GetValueScale();
    this->ScalarType = texture->GetScalarType();
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::UploadBrick(vtkOpenGLRenderWindow* window, int i,
  vtkDataArray* scalars, std::string& error, bool& converted)
{
  const Brick& b = this->Bricks[i];
  const int dims[3] = { b.Texels[1] - b.Texels[0] + 1, b.Texels[3] - b.Texels[2] + 1,
    b.Texels[5] - b.Texels[4] + 1 };
  vtkSmartPointer<vtkDataArray> texels =
    CopyTexels(scalars, this->Size, b.Texels, this->ChannelCount > 0);
  vtkPreIntegrationVolumeTexture* t = this->Textures[i].get();
  const int n = this->ChannelCount;
  const bool ok = n == 0 ? t->Upload(window, texels, dims, this->Promote, error, converted)
    : this->ChannelRGBA
    ? t->UploadRGBA(window, texels, dims, error, this->WholeRanges)
    : t->UploadComponents(window, texels, dims, this->ChannelComponents, n, error,
        this->WholeRanges);
  if (!ok)
  {
    this->Textures[i]->ReleaseGraphicsResources(window);
    return false;
  }
  ++this->Uploads;
  this->LastUse[i] = ++this->UseClock;
  this->PeakResident = std::max(this->PeakResident, this->ResidentBytes());
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::UpdateGradients(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const double spacing[3], const double range[2], std::string& error)
{
  static const int component = 0;
  const double ranges[1][2] = { { range[0], range[1] } };
  return this->UpdateGradients(window, scalars, spacing, &component, ranges, 1, error);
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::UpdateGradients(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars, const double spacing[3], const int* components,
  const double (*ranges)[2], int n, std::string& error)
{
  n = std::max(1, std::min(n, 4));
  std::vector<double> key(spacing, spacing + 3);
  for (int k = 0; k < n; ++k)
  {
    key.insert(key.end(), { static_cast<double>(components[k]), ranges[k][0], ranges[k][1] });
  }
  if (!(this->GradientArray == scalars && scalars->GetMTime() <= this->GradientMTime &&
        key == this->GradientKey))
  {
    this->ReleaseGradients(window);
    this->GradientChannels = n;
    std::copy(components, components + n, this->GradientComponents);
    this->Gradients.resize(this->Textures.size() * n);
    this->GradientArray = scalars;
    this->GradientMTime = scalars->GetMTime();
    this->GradientKey = key;
  }
  if (this->IsStreaming(true))
  {
    return true; // each is made with its brick (MakeResident)
  }
  for (size_t i = 0; i < this->Textures.size(); ++i)
  {
    if (!this->GetGradientTexture(static_cast<int>(i)) &&
      !this->MakeGradient(window, static_cast<int>(i), scalars, error))
    {
      this->ReleaseGradients(window);
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationVolumeBricks::GetGradientTexture(int i, int k) const
{
  const size_t at = static_cast<size_t>(i) * this->GradientChannels + k;
  return k < this->GradientChannels && at < this->Gradients.size() && this->Gradients[at]
    ? this->Gradients[at]->GetTexture()
    : nullptr;
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationVolumeBricks::GetGradientMemorySize() const
{
  vtkIdType sum = 0;
  for (const auto& g : this->Gradients)
  {
    sum += g ? g->GetMemorySize() : 0;
  }
  return sum;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationVolumeBricks::GetBrickExtent(int i, int extent[6]) const
{
  const Brick& b = this->Bricks[i];
  for (int k = 0; k < 6; ++k)
  {
    extent[k] = this->Extent[k & ~1] + b.Texels[k];
  }
}

//------------------------------------------------------------------------------
void vtkPreIntegrationVolumeBricks::GetBrickTexels(int i, int texels[6]) const
{
  std::copy(this->Bricks[i].Texels, this->Bricks[i].Texels + 6, texels);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationVolumeBricks::GetBrickOwned(int i, int owned[6]) const
{
  std::copy(this->Bricks[i].Owned, this->Bricks[i].Owned + 6, owned);
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationVolumeBricks::GetBrickMemorySize(int i) const
{
  return this->TextureBytes(i);
}

//------------------------------------------------------------------------------
vtkIdType vtkPreIntegrationVolumeBricks::GetMemorySize() const
{
  vtkIdType sum = 0;
  for (const auto& t : this->Textures)
  {
    sum += t->GetMemorySize();
  }
  return sum;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkPreIntegrationVolumeBricks::GetTexture(int i) const
{
  return this->Textures[i]->GetTexture();
}

//------------------------------------------------------------------------------
std::vector<int> vtkPreIntegrationVolumeBricks::Order(const vtkPreIntegrationFrame& frame) const
{
  // Along a ray from the eye every index coordinate is monotonic, so the brick grid's
  // coordinate moves away from the eye's brick (clamped into the grid) on every axis: the
  // sum of those distances never decreases along a ray, and sorting by it orders every
  // ray's bricks front to back. Parallel projection: the eye at infinity behind.
  vtkNew<vtkMatrix4x4> eyeToIndex;
  vtkMatrix4x4::Invert(frame.IndexToEye, eyeToIndex);
  const double eye[4] = { 0.0, 0.0, 0.0, 1.0 }, back[4] = { 0.0, 0.0, -1.0, 0.0 };
  double e[4];
  eyeToIndex->MultiplyPoint(frame.Perspective ? eye : back, e);
  int c[3];
  for (int k = 0; k < 3; ++k)
  {
    const int n = this->Pieces[k];
    if (!frame.Perspective)
    {
      c[k] = e[k] >= 0.0 ? 0 : n - 1;
      continue;
    }
    c[k] = 0;
    for (int j = 1; j < n; ++j)
    {
      int owned[2], texels[2];
      this->Piece(k, j, n, owned, texels);
      c[k] += this->Extent[2 * k] + owned[0] <= e[k] / e[3] ? 1 : 0;
    }
  }
  std::vector<int> order(this->Textures.size());
  std::vector<int> key(order.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    const int* g = this->Bricks[i].Grid;
    key[i] = std::abs(g[0] - c[0]) + std::abs(g[1] - c[1]) + std::abs(g[2] - c[2]);
  }
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&key](int a, int b) { return key[a] < key[b]; });
  return order;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::Continuous(const vtkPreIntegrationFrame& frame) const
{
  // The most a slab moves along an index axis: d (x/|z|, y/|z|, -1) in eye coordinates
  // (perspective, |x/|z|| <= (1 + |P02|) / P00 in the viewport), d (0, 0, -1) parallel.
  vtkNew<vtkMatrix4x4> eyeToIndex;
  vtkMatrix4x4::Invert(frame.IndexToEye, eyeToIndex);
  const float* p = frame.Projection; // column-major
  const double tx = frame.Perspective ? (1.0 + std::abs(p[8])) / std::abs(p[0]) : 0.0;
  const double ty = frame.Perspective ? (1.0 + std::abs(p[9])) / std::abs(p[5]) : 0.0;
  const double reach = Ghosts - (this->Cells ? 1.5 : 1.0);
  for (int k = 0; k < 3; ++k)
  {
    const double step = frame.Distance *
      (std::abs(eyeToIndex->GetElement(k, 0)) * tx + std::abs(eyeToIndex->GetElement(k, 1)) * ty +
        std::abs(eyeToIndex->GetElement(k, 2)));
    if (this->Pieces[k] > 1 && !(step <= reach))
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkPreIntegrationVolumeBricks::MakeFrame(const vtkPreIntegrationFrame& frame, int i,
  bool continuous, vtkPreIntegrationFrame& out, double subLo[3], double subHi[3]) const
{
  out = frame;
  const Brick& b = this->Bricks[i];
  // Whole-texture coordinate u = a v + o of the brick's v, per axis.
  double a[3], o[3], lo[3], hi[3];
  for (int k = 0; k < 3; ++k)
  {
    const int e0 = this->Extent[2 * k];
    lo[k] = frame.BoxLoIndex[k];
    hi[k] = frame.BoxHiIndex[k];
    if (this->Intervals[k] > 0)
    {
      lo[k] = std::max(lo[k], static_cast<double>(e0 + b.Owned[2 * k]));
      hi[k] = std::min(hi[k], static_cast<double>(e0 + b.Owned[2 * k + 1]));
    }
    if (!(hi[k] > lo[k]))
    {
      return false; // cropped away
    }
    const double n = this->Size[k];
    const double nb = b.Texels[2 * k + 1] - b.Texels[2 * k] + 1;
    const double t0 = b.Texels[2 * k];
    const double half = (this->Intervals[k] > 0 && this->Cells) ? 0.0 : 0.5;
    a[k] = nb / n;
    o[k] = t0 / n;
    subLo[k] = lo[k];
    subHi[k] = hi[k];
    out.CropLo[k] = static_cast<float>((frame.CropLo[k] - o[k]) / a[k]);
    out.CropHi[k] = static_cast<float>((frame.CropHi[k] - o[k]) / a[k]);
    if (continuous)
    {
      // The whole box clamps the slabs; the brick owns the fronts in [own lo, own hi).
      const bool first = this->Intervals[k] == 0 || b.Owned[2 * k] == 0;
      const bool last = this->Intervals[k] == 0 || b.Owned[2 * k + 1] == this->Intervals[k];
      out.BoxLo[k] = static_cast<float>((frame.BoxLo[k] - o[k]) / a[k]);
      out.BoxHi[k] = static_cast<float>((frame.BoxHi[k] - o[k]) / a[k]);
      out.OwnLo[k] = first ? -1e30f : static_cast<float>((b.Owned[2 * k] - t0 + half) / nb);
      out.OwnHi[k] = last ? 1e30f : static_cast<float>((b.Owned[2 * k + 1] - t0 + half) / nb);
    }
    else
    {
      out.BoxLoIndex[k] = lo[k];
      out.BoxHiIndex[k] = hi[k];
      out.BoxLo[k] = static_cast<float>((lo[k] - e0 - t0 + half) / nb);
      out.BoxHi[k] = static_cast<float>((hi[k] - e0 - t0 + half) / nb);
    }
  }
  out.Owned = continuous;
  for (int c = 0; c < 8 && !continuous; ++c)
  {
    const double p[4] = { (c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1],
      (c & 4) ? hi[2] : lo[2], 1.0 };
    double e[4];
    frame.IndexToEye->MultiplyPoint(p, e);
    for (int k = 0; k < 3; ++k)
    {
      out.Corners[c][k] = e[k] / e[3];
    }
  }
  // Eye -> brick texture: v = (u - o) / a on each row (column-major; row 3 is (0 0 0 1)).
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      out.EyeToTexture[c * 4 + r] = static_cast<float>(
        (frame.EyeToTexture[c * 4 + r] - o[r] * frame.EyeToTexture[c * 4 + 3]) / a[r]);
    }
  }
  // A plane p . (u, 1) >= 0 in whole-texture coordinates, in the brick's.
  for (size_t q = 0; q + 3 < out.ClipPlanes.size(); q += 4)
  {
    const float* p = frame.ClipPlanes.data() + q;
    double w = p[3];
    for (int k = 0; k < 3; ++k)
    {
      out.ClipPlanes[q + k] = static_cast<float>(p[k] * a[k]);
      w += p[k] * o[k];
    }
    out.ClipPlanes[q + 3] = static_cast<float>(w);
  }
  // Cut slabs: every brick on the same planes (the continuous bricks are sliced on the
  // whole box's).
  out.WorldLattice = out.WorldLattice || !continuous;
  return true;
}

//------------------------------------------------------------------------------
void vtkPreIntegrationVolumeBricks::ReleaseGraphicsResources(vtkWindow* window)
{
  for (auto& t : this->Textures)
  {
    t->ReleaseGraphicsResources(window);
  }
  this->Textures.clear();
  this->ReleaseGradients(window);
}

//------------------------------------------------------------------------------
void vtkPreIntegrationVolumeBricks::Drop()
{
  for (auto& t : this->Textures)
  {
    t->Drop();
  }
  for (auto& g : this->Gradients)
  {
    if (g)
    {
      g->Drop();
    }
  }
  this->Textures.clear();
  this->Gradients.clear();
  this->GradientArray = nullptr;
}
