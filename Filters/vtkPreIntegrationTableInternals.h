/**
 * Private to vtkPreIntegrationTable: the sampled transfer functions and the three
 * integrators (not wrapped, not installed). The table math knows no OpenGL and no
 * pipeline: vtkPreIntegrationTable checks the settings, allocates the table and reports.
 *
 * Where it lives: the sampling in vtkPreIntegrationTableSampling.cxx, one file per
 * integrator (vtkPreIntegrationTableExact.cxx with its interval model in
 * ...ExactModel.{h,cxx}, ...IntegralFunctions.cxx, ...BruteForce.cxx) and what they share
 * in vtkPreIntegrationTableIntegrators.h.
 *
 * The model (DESIGN.md section 1): extinction tau(s) = -ln(1 - alpha_u(s)) / u, emission
 * c(s) tau(s), a slab of length d with the scalar linear from sf to sb.
 *
 * "Sampled" transfer functions: the scalar axis [lo, hi] is cut at breakpoints, a uniform
 * grid of SubSamples points per table bin plus every node of both transfer functions,
 * where VTK itself evaluates the functions (GetTable / GetValue / GetColor; at nodes from
 * both sides, so jumps are kept). Between two breakpoints (a "piece") alpha_u is taken
 * linear, so the piece's extinction is the exact mean of -ln(1 - alpha_u) / u over the
 * piece, and the colour is linear. For VTK's
 * piecewise-linear functions (default midpoint/sharpness) this is exact up to the
 * resolution of the nodes' own interpolation; BruteForce composites these pieces exactly.
 */
#ifndef vtkPreIntegrationTableInternals_h
#define vtkPreIntegrationTableInternals_h

#include <functional>
#include <string>
#include <vector>

class vtkVolumeProperty;

namespace vtkPreIntegrationTableInternals
{

/// Breakpoints per table bin of the uniform part of the sampling.
constexpr int SubSamples = 16;

/// The default clamp: alpha_u <= 1 - AlphaEpsilon keeps tau finite where alpha_u = 1
/// (tau <= 69 / u: a slab of d >= 0.17 u is then opaque to 1e-5, as VTK's correction).
/// The filter's TransparencyFloor replaces it (the mapper's gradient opacity: 1e-7).
constexpr double AlphaEpsilon = 1e-30;

/// Returns false to abort the computation.
using ProgressFunction = std::function<bool(double)>;

struct SampledTransferFunction
{
  int TableSize = 0;
  double Lo = 0.0;
  double Hi = 1.0;
  double Delta = 1.0; // (Hi - Lo) / (TableSize - 1)

  std::vector<double> X;          // breakpoints, size P + 1
  std::vector<double> PieceDepth; // per piece: mean tau times its length / Delta, size P
  std::vector<double> PieceColor; // per piece: RGB at its start, RGB at its end, 6 P
  std::vector<int> BinStart;      // size N: breakpoint index of table value m
  std::vector<double> NodeTau;    // tau at the N table values (the diagonal)
  std::vector<double> NodeColor;  // colour at the N table values, 3 N

  /// Samples component 0 of the property over [lo, hi] for a table of n values, alpha_u
  /// clamped to 1 - transparencyFloor. Returns an empty string on success, otherwise
  /// what is wrong.
  std::string Build(vtkVolumeProperty* property, double lo, double hi, int n,
    double transparencyFloor = AlphaEpsilon);

  int GetNumberOfPieces() const { return static_cast<int>(this->PieceDepth.size()); }
};

/// Each fills out (4 N N floats, premultiplied RGBA, index 4 (sb N + sf)) and, unless it
/// is nullptr, front (the same layout: the front-weighted table C_f RGB, A_f; see
/// vtkPreIntegrationTable::SetComputeFrontWeighted). They return false when aborted
/// through progress.
bool ComputeExact(const SampledTransferFunction& tf, double d, float* out, float* front,
  const ProgressFunction& progress);
bool ComputeIntegralFunctions(const SampledTransferFunction& tf, double d, float* out,
  float* front, const ProgressFunction& progress);
bool ComputeBruteForce(const SampledTransferFunction& tf, double d, float* out, float* front,
  const ProgressFunction& progress);

}

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationTableInternals.h
