// vtkPreIntegrationSlicer: the CPU geometry of view-aligned slices, the entry and the
// exit surfaces of a box in eye coordinates. Knows no OpenGL, no volume and no
// transfer function.
#include "vtkPreIntegrationSlicer.h"

#include <algorithm>
#include <cmath>

namespace
{
// The 12 box edges as corner pairs (lower index first: the same edge always gives the
// same floating-point intersection, which keeps shared polygon edges identical).
const int Edges[12][2] = { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 }, { 4, 6 },
  { 5, 7 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };

// The 6 faces, corners in cyclic order.
const int Faces[6][4] = { { 0, 2, 6, 4 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 },
  { 0, 1, 3, 2 }, { 4, 5, 7, 6 } };

void EdgePoint(const double corners[8][3], int i, int j, double z, double p[3])
{
  if (i > j)
  {
    std::swap(i, j);
  }
  const double* a = corners[i];
  const double* b = corners[j];
  const double t = (z - a[2]) / (b[2] - a[2]);
  p[0] = a[0] + t * (b[0] - a[0]);
  p[1] = a[1] + t * (b[1] - a[1]);
  p[2] = z;
}

void AppendFan(const double (*poly)[3], int n, std::vector<float>& out)
{
  for (int k = 1; k + 1 < n; ++k)
  {
    for (int v : { 0, k, k + 1 })
    {
      out.push_back(static_cast<float>(poly[v][0]));
      out.push_back(static_cast<float>(poly[v][1]));
      out.push_back(static_cast<float>(poly[v][2]));
    }
  }
}

double BoxScale(const double corners[8][3])
{
  double s = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    s = std::max(s, std::abs(corners[7][k] - corners[0][k]));
    s = std::max(s, std::abs(corners[6][k] - corners[1][k]));
  }
  return s;
}

// The box faces facing the camera (front) or away from it, clipped to z < zCut.
void AppendFaces(
  const double corners[8][3], bool perspective, double zCut, bool front, std::vector<float>& out)
{
  double center[3] = { 0.0, 0.0, 0.0 };
  for (int c = 0; c < 8; ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      center[k] += corners[c][k] / 8.0;
    }
  }
  for (const auto& f : Faces)
  {
    const double* p0 = corners[f[0]];
    const double* p1 = corners[f[1]];
    const double* p3 = corners[f[3]];
    double u[3], v[3], n[3], fc[3];
    for (int k = 0; k < 3; ++k)
    {
      u[k] = p1[k] - p0[k];
      v[k] = p3[k] - p0[k];
      fc[k] = 0.25 * (corners[f[0]][k] + corners[f[1]][k] + corners[f[2]][k] + corners[f[3]][k]);
    }
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    // Orient outwards.
    if (n[0] * (fc[0] - center[0]) + n[1] * (fc[1] - center[1]) + n[2] * (fc[2] - center[2]) < 0)
    {
      n[0] = -n[0];
      n[1] = -n[1];
      n[2] = -n[2];
    }
    // Rays enter through faces whose outer side holds the eye (or faces the viewer).
    const double facing =
      perspective ? -(n[0] * fc[0] + n[1] * fc[1] + n[2] * fc[2]) : n[2];
    if (front ? !(facing > 0.0) : !(facing < 0.0))
    {
      continue;
    }
    // Keep the part behind zCut (Sutherland-Hodgman against one plane).
    double poly[8][3];
    int m = 0;
    for (int i = 0; i < 4; ++i)
    {
      const int a = f[i];
      const int b = f[(i + 1) % 4];
      const bool inA = corners[a][2] < zCut;
      const bool inB = corners[b][2] < zCut;
      if (inA)
      {
        std::copy(corners[a], corners[a] + 3, poly[m++]);
      }
      if (inA != inB)
      {
        EdgePoint(corners, a, b, zCut, poly[m++]);
      }
    }
    if (m >= 3)
    {
      AppendFan(poly, m, out);
    }
  }
}
}

void vtkPreIntegrationSlicer::ZRange(const double corners[8][3], double& zMin, double& zMax)
{
  zMin = zMax = corners[0][2];
  for (int c = 1; c < 8; ++c)
  {
    zMin = std::min(zMin, corners[c][2]);
    zMax = std::max(zMax, corners[c][2]);
  }
}

int vtkPreIntegrationSlicer::SliceBox(const double corners[8][3], double z, double poly[12][3])
{
  double pts[12][3];
  int n = 0;
  for (const auto& e : Edges)
  {
    const bool below0 = corners[e[0]][2] < z;
    const bool below1 = corners[e[1]][2] < z;
    if (below0 != below1)
    {
      EdgePoint(corners, e[0], e[1], z, pts[n++]);
    }
  }
  if (n < 3)
  {
    return 0;
  }
  // A plane through a corner meets several edges there: merge coincident points.
  const double tol = 1e-9 * std::max(BoxScale(corners), 1e-300);
  int m = 0;
  for (int i = 0; i < n; ++i)
  {
    bool dup = false;
    for (int j = 0; j < m && !dup; ++j)
    {
      dup = std::abs(pts[i][0] - pts[j][0]) <= tol && std::abs(pts[i][1] - pts[j][1]) <= tol;
    }
    if (!dup)
    {
      std::copy(pts[i], pts[i] + 3, pts[m++]);
    }
  }
  if (m < 3)
  {
    return 0;
  }
  // The section is convex: order its vertices by angle around the centroid.
  double cx = 0.0, cy = 0.0;
  for (int i = 0; i < m; ++i)
  {
    cx += pts[i][0];
    cy += pts[i][1];
  }
  cx /= m;
  cy /= m;
  int order[12];
  double angle[12];
  for (int i = 0; i < m; ++i)
  {
    order[i] = i;
    angle[i] = std::atan2(pts[i][1] - cy, pts[i][0] - cx);
  }
  std::sort(order, order + m, [&](int a, int b) { return angle[a] < angle[b]; });
  for (int i = 0; i < m; ++i)
  {
    std::copy(pts[order[i]], pts[order[i]] + 3, poly[i]);
  }
  return m;
}

int vtkPreIntegrationSlicer::BuildSlices(const double corners[8][3], double d, double zCut,
  std::vector<float>& out, double& zTop, std::vector<std::array<int, 3>>* planes)
{
  double zMin, zMax;
  ZRange(corners, zMin, zMax);
  zTop = zMax;
  if (!(d > 0.0) || !(zMax > zMin))
  {
    return 0;
  }
  // Planes z_m = zTop - (m + 1/2) d with zMin < z_m < zCut, farthest (largest m) first.
  const long mLast = static_cast<long>(std::ceil((zMax - zMin) / d - 0.5)) - 1;
  const long mFirst = std::max(0L, static_cast<long>(std::floor((zMax - zCut) / d - 0.5)) + 1);
  int slices = 0;
  double poly[12][3];
  for (long m = mLast; m >= mFirst; --m)
  {
    const double z = zMax - (static_cast<double>(m) + 0.5) * d;
    if (z <= zMin || z >= zCut)
    {
      continue;
    }
    const int n = SliceBox(corners, z, poly);
    if (n >= 3)
    {
      const int first = static_cast<int>(out.size() / 3);
      AppendFan(poly, n, out);
      ++slices;
      if (planes)
      {
        planes->push_back({ static_cast<int>(m), first, static_cast<int>(out.size() / 3) - first });
      }
    }
  }
  return slices;
}

int vtkPreIntegrationSlicer::BuildExit(
  const double corners[8][3], bool perspective, double zCut, std::vector<float>& out)
{
  const size_t start = out.size();
  AppendFaces(corners, perspective, zCut, false, out);
  return static_cast<int>((out.size() - start) / 3);
}

int vtkPreIntegrationSlicer::BuildBrickSlices(const std::vector<std::array<double, 24>>& bricks,
  double zTop, double d, double zCut, std::vector<float>& out,
  std::vector<std::array<int, 3>>* planes)
{
  if (bricks.empty() || !(d > 0.0))
  {
    return 0;
  }
  std::vector<double> zLo(bricks.size()), zHi(bricks.size());
  double zMin = zTop;
  for (size_t b = 0; b < bricks.size(); ++b)
  {
    ZRange(reinterpret_cast<const double(*)[3]>(bricks[b].data()), zLo[b], zHi[b]);
    zMin = std::min(zMin, zLo[b]);
  }
  const long mLast = static_cast<long>(std::ceil((zTop - zMin) / d - 0.5)) - 1;
  const long mFirst = std::max(0L, static_cast<long>(std::floor((zTop - zCut) / d - 0.5)) + 1);
  int count = 0;
  double poly[12][3];
  for (long m = mLast; m >= mFirst; --m)
  {
    const double z = zTop - (static_cast<double>(m) + 0.5) * d;
    if (z >= zCut)
    {
      continue;
    }
    bool any = false;
    const int first = static_cast<int>(out.size() / 3);
    for (size_t b = 0; b < bricks.size(); ++b)
    {
      if (z < zLo[b] || z > zHi[b])
      {
        continue; // (a plane through a shared face: SliceBox gives it to one brick)
      }
      const int n = SliceBox(reinterpret_cast<const double(*)[3]>(bricks[b].data()), z, poly);
      if (n >= 3)
      {
        AppendFan(poly, n, out);
        any = true;
      }
    }
    if (any)
    {
      ++count;
      if (planes)
      {
        planes->push_back({ static_cast<int>(m), first, static_cast<int>(out.size() / 3) - first });
      }
    }
  }
  return count;
}

int vtkPreIntegrationSlicer::BuildEntry(
  const double corners[8][3], bool perspective, double zCut, std::vector<float>& out)
{
  const size_t start = out.size();
  AppendFaces(corners, perspective, zCut, true, out);
  // The near plane's cross section of the box, when the near plane cuts it.
  double poly[12][3];
  const int n = SliceBox(corners, zCut, poly);
  if (n >= 3)
  {
    AppendFan(poly, n, out);
  }
  return static_cast<int>((out.size() - start) / 3);
}
