// What the three table integrators (Exact, IntegralFunctions, BruteForce) share: the
// closed-form weights of one slab, the batched parallel loop with progress, the diagonal.
// Private to vtkPreIntegrationTable (not wrapped, not installed). The table math knows no
// OpenGL and no pipeline: it fills a float array and reports progress through a callback.
#ifndef vtkPreIntegrationTableIntegrators_h
#define vtkPreIntegrationTableIntegrators_h

#include "vtkPreIntegrationTableInternals.h"

#include "vtkSMPTools.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>

namespace vtkPreIntegrationTableInternals
{

/// A slab of optical depth a > 0 whose colour is linear in the optical depth, from c0 at
/// its front to c1 at its back: C = c0 (alpha - e1) + c1 e1, with
/// e1 = int_0^1 t a exp(-a t) dt = alpha / a - exp(-a).
struct DepthWeights
{
  double Transmittance; // exp(-a)
  double Alpha;         // 1 - exp(-a)
  double E1;
};

/// The weights of depth a, given 1 / a (callers often have it at hand).
inline DepthWeights Weights(double a, double inverseA)
{
  const double em = std::expm1(-a);
  DepthWeights w;
  w.Transmittance = 1.0 + em;
  w.Alpha = -em;
  w.E1 = w.Alpha * inverseA - w.Transmittance;
  return w;
}

/// The weights of depth a > 0.
inline DepthWeights Weights(double a)
{
  return Weights(a, 1.0 / a);
}

/// The coefficients 1 / (k! (k + 3)) of SecondMoment's series, computed at compile time.
struct SecondMomentSeries
{
  static constexpr int Terms = 17;
  double C[Terms];
  constexpr SecondMomentSeries()
    : C{}
  {
    double factorial = 1.0;
    for (int k = 0; k < Terms; ++k)
    {
      factorial *= k > 0 ? k : 1;
      this->C[k] = 1.0 / (factorial * (k + 3));
    }
  }
};
inline constexpr SecondMomentSeries SecondMomentCoefficients{};

/// e2 = int_0^1 t^2 a exp(-a t) dt of the depth a of w: the weight of a quadratic term,
/// for the front-weighted table, whose integrand (lighting weight x colour) is quadratic
/// on a piece. The recurrence e2 = 2 e1 / a - exp(-a) loses ~1/a^2 digits for small a,
/// hence a series there.
inline double SecondMoment(double a, const DepthWeights& w)
{
  if (a >= 0.5)
  {
    return 2.0 * w.E1 / a - w.Transmittance;
  }
  // a sum_k (-a)^k / (k! (k + 3)), Horner; 17 terms: the 18th is < 0.5^17 / 17! ~ 2e-20
  double sum = 0.0;
  for (int k = SecondMomentSeries::Terms - 1; k >= 0; --k)
  {
    sum = SecondMomentCoefficients.C[k] - a * sum;
  }
  return a * sum;
}

/// int_0^1 l(t) c(t) a exp(-a t) dt for l and c linear on a piece of depth a (l0, c0 at
/// its front, l1, c1 at its back): the weighted emission of a constant-tau piece.
inline double WeightedEmission(
  const DepthWeights& w, double e2, double l0, double l1, double c0, double c1)
{
  const double dl = l1 - l0, dc = c1 - c0;
  return l0 * c0 * w.Alpha + (l0 * dc + c0 * dl) * w.E1 + dl * dc * e2;
}

/// Runs f over [first, last) in sequential batches, each in parallel, reporting progress
/// between batches: about one batch per 2^18 table entries (small tables run in one).
/// Returns false when progress asks to abort.
template <typename Functor>
bool RunBatched(vtkIdType first, vtkIdType last, int tableSize, Functor& f,
  const ProgressFunction& progress)
{
  const vtkIdType total = last - first;
  if (total <= 0)
  {
    return !progress || progress(1.0);
  }
  const vtkIdType entries = static_cast<vtkIdType>(tableSize) * tableSize;
  const vtkIdType batches =
    std::min<vtkIdType>(total, std::max<vtkIdType>(1, std::min<vtkIdType>(20, entries >> 18)));
  for (vtkIdType b = 0; b < batches; ++b)
  {
    const vtkIdType b0 = first + total * b / batches;
    const vtkIdType b1 = first + total * (b + 1) / batches;
    vtkSMPTools::For(b0, b1, 1, f);
    if (progress && !progress(static_cast<double>(b + 1) / batches))
    {
      return false;
    }
  }
  return true;
}

/// The constant slabs of the diagonal: alpha = 1 - exp(-d tau(s)), C = c(s) alpha.
void WriteDiagonal(const SampledTransferFunction& tf, double d, float* out);

/// The diagonal of the front-weighted table: a constant slab of depth a = d tau(s) has
/// A_f = int_0^1 (1 - t) a exp(-a t) dt = alpha - e1 and C_f = c(s) A_f.
void WriteFrontDiagonal(const SampledTransferFunction& tf, double d, float* front);

}

#endif
// VTK-HeaderTest-Exclude: vtkPreIntegrationTableIntegrators.h
