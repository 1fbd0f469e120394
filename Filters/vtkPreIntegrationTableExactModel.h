// The Exact integrator's interval model: per bin interval of the sampled transfer
// functions, its optical depth and, on 1, 2, 4, 8, 16 equal-depth parts, the mean and
// L2-best slope of the colour (and, for the front-weighted table, of the position times
// the colour) as functions of the optical depth. Private to vtkPreIntegrationTable (not
// wrapped, not installed); vtkPreIntegrationTableExact.cxx runs the kernel over it. The
// table math knows no OpenGL and no pipeline.
#ifndef vtkPreIntegrationTableExactModel_h
#define vtkPreIntegrationTableExactModel_h

#include "vtkPreIntegrationTableInternals.h"

#include <cstddef>
#include <vector>

namespace vtkPreIntegrationTableInternals
{

// Levels of the model: P equal-depth parts per interval (see vtkPreIntegrationTableExact.cxx).
constexpr int MaxSegments = 16;                   // P in 1, 2, 4, 8, 16
constexpr int SegmentsPerInterval = 2 * MaxSegments - 1; // all levels
constexpr int SegmentStride = 6;                  // mean RGB, slope RGB
constexpr double MaxSegmentDepth = 0.1;           // a = A / P above this: next level

// Front-weighted table: g = t (c, 1), t the geometric position in the interval (see
// vtkPreIntegrationTableExact.cxx).
constexpr int MomentStride = 8; // mean RGBA, slope RGBA of t (c, 1)

struct IntervalModel
{
  int Intervals = 0;
  std::vector<double> Depth;    // per interval: optical depth per unit sub-slab length
  std::vector<double> InverseDepth; // 1 / Depth (0 where Depth is 0)
  std::vector<double> Segments; // per interval: SegmentsPerInterval x SegmentStride
  std::vector<double> Moments;  // front-weighted only: SegmentsPerInterval x MomentStride

  const double* Level(int m, int p) const
  {
    return this->Segments.data() +
      (static_cast<size_t>(m) * SegmentsPerInterval + (p - 1)) * SegmentStride;
  }

  const double* MomentLevel(int m, int p) const
  {
    return this->Moments.data() +
      (static_cast<size_t>(m) * SegmentsPerInterval + (p - 1)) * MomentStride;
  }

  /// Builds every interval (in parallel); with front also the moments of g.
  void Build(const SampledTransferFunction& tf, bool front);
  /// Depth and colour levels of interval m; phi: scratch, left normalised (0 ... 1).
  void BuildInterval(const SampledTransferFunction& tf, int m, std::vector<double>& phi);
  /// The levels of g of interval m, from the phi BuildInterval left.
  void BuildMoments(const SampledTransferFunction& tf, int m, const std::vector<double>& phi);
};

}

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationTableExactModel.h
