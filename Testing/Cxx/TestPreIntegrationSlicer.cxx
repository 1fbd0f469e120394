// CPU geometry of the slices (vtkPreIntegrationSlicer, private): polygons are convex,
// ordered, have at most 6 vertices and lie on their plane; the slices' areas times the
// spacing add up to the box's volume; slices are farthest first and stop at the near
// cut; the entry surface is the projection of the box (its area equals the box's
// silhouette for a parallel view) or, with the camera inside, the near cross section.
#include "vtkPreIntegrationSlicer.h"

#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkTransform.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <vector>

namespace
{
int failures = 0;
void Check(bool ok, const char* what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

// Corners of the box [0,a] x [0,b] x [0,c] turned by t, placed at z offset.
void Box(double a, double b, double c, vtkTransform* t, double corners[8][3])
{
  for (int i = 0; i < 8; ++i)
  {
    const double p[3] = { (i & 1) ? a : 0.0, (i & 2) ? b : 0.0, (i & 4) ? c : 0.0 };
    t->TransformPoint(p, corners[i]);
  }
}

// Sum of the triangles' areas projected on xy (all lie in z planes).
double Area(const std::vector<float>& tris, size_t first, size_t last)
{
  double area = 0.0;
  for (size_t i = first; i + 8 < last + 1 && i < last; i += 9)
  {
    const double ux = tris[i + 3] - tris[i], uy = tris[i + 4] - tris[i + 1];
    const double vx = tris[i + 6] - tris[i], vy = tris[i + 7] - tris[i + 1];
    area += 0.5 * std::abs(ux * vy - uy * vx);
  }
  return area;
}
}

int TestPreIntegrationSlicer(int, char*[])
{
  vtkNew<vtkTransform> t;
  t->Translate(1.0, -2.0, -100.0);
  t->RotateWXYZ(37.0, 0.3, 1.0, 0.2);
  t->RotateWXYZ(20.0, 1.0, 0.0, 0.0);
  double corners[8][3];
  Box(30.0, 20.0, 10.0, t, corners);
  double zMin, zMax;
  vtkPreIntegrationSlicer::ZRange(corners, zMin, zMax);

  // Every cross section: a convex polygon of 3..6 vertices on its plane.
  int maxVerts = 0;
  for (double z = zMin + 0.01; z < zMax; z += 0.37)
  {
    double poly[12][3];
    const int n = vtkPreIntegrationSlicer::SliceBox(corners, z, poly);
    maxVerts = std::max(maxVerts, n);
    Check(n >= 3 && n <= 6, "a cross section has 3 to 6 vertices");
    double sign = 0.0;
    for (int i = 0; i < n; ++i)
    {
      Check(std::abs(poly[i][2] - z) < 1e-9, "vertices lie on the plane");
      const double* p0 = poly[i];
      const double* p1 = poly[(i + 1) % n];
      const double* p2 = poly[(i + 2) % n];
      const double cross =
        (p1[0] - p0[0]) * (p2[1] - p1[1]) - (p1[1] - p0[1]) * (p2[0] - p1[0]);
      Check(sign == 0.0 || cross * sign > -1e-9, "convex and ordered");
      sign = sign == 0.0 ? cross : sign;
    }
  }
  Check(maxVerts >= 5, "cross sections with more than 4 vertices");
  {
    // A cube seen along its diagonal: the middle section is a regular hexagon.
    vtkNew<vtkTransform> diag;
    diag->RotateWXYZ(std::acos(1.0 / std::sqrt(3.0)) * 180.0 / vtkMath::Pi(), 1.0, -1.0, 0.0);
    diag->Translate(-10.0, -10.0, -10.0);
    double cube[8][3];
    Box(20.0, 20.0, 20.0, diag, cube);
    double hexagon[12][3];
    Check(vtkPreIntegrationSlicer::SliceBox(cube, 0.0, hexagon) == 6,
      "the cube's middle section along its diagonal is a hexagon");
    double cubeMin, cubeMax;
    vtkPreIntegrationSlicer::ZRange(cube, cubeMin, cubeMax);
    Check(std::abs(cubeMax - 10.0 * std::sqrt(3.0)) < 1e-9, "the cube's depth is its diagonal");
  }
  double none[12][3];
  Check(vtkPreIntegrationSlicer::SliceBox(corners, zMax + 1.0, none) == 0, "beyond the box: none");

  // Slices: area x spacing = volume (6000), farthest first.
  for (double d : { 1.0, 0.25, 3.0 })
  {
    std::vector<float> tris;
    double zTop = 0.0;
    const int n = vtkPreIntegrationSlicer::BuildSlices(corners, d, 0.0, tris, zTop);
    const double volume = Area(tris, 0, tris.size()) * d;
    std::printf("d = %g: %d slices, volume %.2f (box 6000), zTop %.3f (max z %.3f)\n", d, n,
      volume, zTop, zMax);
    Check(std::abs(volume - 6000.0) < 0.01 * 6000.0, "slice areas x spacing = box volume");
    Check(zTop == zMax, "the lattice is anchored at the nearest corner");
    Check(std::abs(n - (zMax - zMin) / d) <= 1.0, "one slice per spacing");
    float last = -1e30f;
    bool ordered = true;
    for (size_t i = 2; i < tris.size(); i += 3)
    {
      ordered = ordered && tris[i] >= last - 1e-4f;
      last = tris[i];
    }
    Check(ordered, "slices are emitted farthest first");
  }

  // The near cut: no slice at or in front of it, and the entry surface includes the
  // cross section there.
  {
    const double zCut = 0.5 * (zMin + zMax);
    std::vector<float> tris;
    double zTop = 0.0;
    vtkPreIntegrationSlicer::BuildSlices(corners, 1.0, zCut, tris, zTop);
    bool behind = true;
    for (size_t i = 2; i < tris.size(); i += 3)
    {
      behind = behind && tris[i] < zCut;
    }
    Check(behind, "slices lie behind the near cut");
    std::vector<float> entry;
    const int verts = vtkPreIntegrationSlicer::BuildEntry(corners, true, zCut, entry);
    Check(verts > 0 && verts % 3 == 0, "entry surface with the near cut");
    bool inFront = true;
    for (size_t i = 2; i < entry.size(); i += 3)
    {
      inFront = inFront && entry[i] <= zCut + 1e-4;
    }
    Check(inFront, "the entry surface lies behind the near cut");
  }

  // Parallel view of an axis-aligned box 30 x 20 x 10 seen along -z: the entry surface is
  // its front face (600), and nothing else.
  {
    vtkNew<vtkTransform> id;
    id->Translate(0.0, 0.0, -50.0);
    Box(30.0, 20.0, 10.0, id, corners);
    std::vector<float> entry;
    vtkPreIntegrationSlicer::BuildEntry(corners, false, 0.0, entry);
    const double area = Area(entry, 0, entry.size());
    std::printf("front face area %.3f (600)\n", area);
    Check(std::abs(area - 600.0) < 1e-3, "the entry surface is the front face");
    // Turned: the entry surface covers the box's silhouette once (three faces).
    std::vector<float> turned;
    Box(30.0, 20.0, 10.0, t, corners);
    vtkPreIntegrationSlicer::BuildEntry(corners, false, 0.0, turned);
    double silhouette = 0.0;
    {
      // Area of the convex hull of the projected corners (gift wrapping).
      std::vector<std::array<double, 2>> pts;
      for (auto& c : corners)
      {
        pts.push_back({ c[0], c[1] });
      }
      size_t start = 0;
      for (size_t i = 1; i < pts.size(); ++i)
      {
        if (pts[i][0] < pts[start][0])
        {
          start = i;
        }
      }
      std::vector<size_t> hull;
      size_t p = start;
      do
      {
        hull.push_back(p);
        size_t q = (p + 1) % pts.size();
        for (size_t r = 0; r < pts.size(); ++r)
        {
          const double cross = (pts[q][0] - pts[p][0]) * (pts[r][1] - pts[p][1]) -
            (pts[q][1] - pts[p][1]) * (pts[r][0] - pts[p][0]);
          if (cross < 0)
          {
            q = r;
          }
        }
        p = q;
      } while (p != start && hull.size() <= pts.size());
      for (size_t i = 0; i < hull.size(); ++i)
      {
        const auto& a = pts[hull[i]];
        const auto& b = pts[hull[(i + 1) % hull.size()]];
        silhouette += 0.5 * (a[0] * b[1] - b[0] * a[1]);
      }
      silhouette = std::abs(silhouette);
    }
    const double covered = Area(turned, 0, turned.size());
    std::printf("entry area %.3f, silhouette %.3f\n", covered, silhouette);
    Check(std::abs(covered - silhouette) < 1e-3 * silhouette, "the entry surface covers the "
                                                               "silhouette once");
  }
  return failures != 0;
}
