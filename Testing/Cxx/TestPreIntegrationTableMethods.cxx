// Properties of the table that the model fixes, for every method:
// - diagonal (sf = sb) = VTK's opacity correction 1 - (1 - alpha_u)^(d/u), colour c alpha;
// - alpha symmetric in (sf, sb);
// - colour asymmetric exactly as the model says (constant opacity, colour linear in s:
//   closed form);
// - Exact agrees with BruteForce to 1e-5;
// - IntegralFunctions: alpha exact (agrees with Exact), colour error measured and printed.
#include "PreIntegrationTestUtilities.h"

namespace
{
const char* Name(int method)
{
  return vtkPreIntegrationTable::GetMethodAsString(method);
}

int CheckDiagonalAndSymmetry(vtkVolumeProperty* property, double lo, double hi, int n, double d)
{
  int failures = 0;
  const double u = property->GetScalarOpacityUnitDistance();
  const double delta = (hi - lo) / (n - 1);
  for (int method = vtkPreIntegrationTable::Exact; method <= vtkPreIntegrationTable::BruteForce;
       ++method)
  {
    const std::vector<double> t = preint_test::ComputeTable(property, lo, hi, n, d, method);
    if (t.empty())
    {
      std::cerr << Name(method) << ": no table\n";
      return 1;
    }
    double diag = 0.0, sym = 0.0;
    for (int i = 0; i < n; ++i)
    {
      const double s = lo + i * delta;
      const double alphaU = property->GetScalarOpacity()->GetValue(s); // VTK's evaluation
      double c[3];
      if (property->GetColorChannels() == 3)
      {
        property->GetRGBTransferFunction()->GetColor(s, c);
      }
      else
      {
        c[0] = c[1] = c[2] = property->GetGrayTransferFunction()->GetValue(s);
      }
      const double alpha = 1.0 - std::pow(1.0 - alphaU, d / u);
      const double* e = &t[4 * (static_cast<size_t>(i) * n + i)];
      diag = std::max(diag, std::abs(e[3] - alpha));
      for (int k = 0; k < 3; ++k)
      {
        diag = std::max(diag, std::abs(e[k] - c[k] * alpha));
      }
      for (int j = 0; j < n; ++j)
      {
        sym = std::max(sym,
          std::abs(t[4 * (static_cast<size_t>(j) * n + i) + 3] -
            t[4 * (static_cast<size_t>(i) * n + j) + 3]));
      }
    }
    std::cout << Name(method) << " d " << d << ": diagonal error " << diag
              << ", alpha asymmetry " << sym << "\n";
    if (!(diag <= 1e-5) || !(sym <= 1e-6))
    {
      std::cerr << "FAILED: " << Name(method) << " d " << d << " diagonal " << diag
                << " (<= 1e-5), alpha asymmetry " << sym << " (<= 1e-6)\n";
      ++failures;
    }
  }
  return failures;
}

// Constant alpha_u, colour from red at lo to blue at hi, linear in s. For the slab from s_i
// to s_j: A = d tau, red linear in w from r_i to r_j, so
//   C_red = r_i (alpha - E1) + r_j E1, E1 = int_0^1 w A exp(-A w) dw = alpha / A - exp(-A).
int CheckColourOrder(double d)
{
  const int n = 64;
  const double lo = 0.0, hi = 100.0, alphaU = 0.3, u = 1.5;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(lo, alphaU);
  opacity->AddPoint(hi, alphaU);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(lo, 1, 0, 0);
  color->AddRGBPoint(hi, 0, 0, 1);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  property->SetScalarOpacityUnitDistance(u);
  const double tau = -std::log(1.0 - alphaU) / u;
  const double a = d * tau;
  const double alpha = 1.0 - std::exp(-a);
  const double e1 = alpha / a - std::exp(-a);
  int failures = 0;
  for (int method = vtkPreIntegrationTable::Exact; method <= vtkPreIntegrationTable::BruteForce;
       method += 2) // IntegralFunctions ignores the order by design
  {
    const std::vector<double> t = preint_test::ComputeTable(property, lo, hi, n, d, method);
    double err = 0.0;
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double ri = 1.0 - static_cast<double>(i) / (n - 1);
        const double rj = 1.0 - static_cast<double>(j) / (n - 1);
        const double red = i == j ? ri * alpha : ri * (alpha - e1) + rj * e1;
        const double blue = i == j ? (1 - ri) * alpha : (1 - ri) * (alpha - e1) + (1 - rj) * e1;
        const double* e = &t[4 * (static_cast<size_t>(j) * n + i)];
        err = std::max({ err, std::abs(e[0] - red), std::abs(e[1]), std::abs(e[2] - blue),
          std::abs(e[3] - alpha) });
      }
    }
    // The front dominates: red from lo to hi exceeds red from hi to lo.
    const double fwd = t[4 * (static_cast<size_t>(n - 1) * n + 0)];
    const double bwd = t[4 * (static_cast<size_t>(0) * n + n - 1)];
    std::cout << Name(method) << " d " << d << ": colour-order error " << err << ", red lo->hi "
              << fwd << " hi->lo " << bwd << "\n";
    if (!(err <= 1e-5) || !(fwd > bwd))
    {
      std::cerr << "FAILED: " << Name(method) << " colour order d " << d << "\n";
      ++failures;
    }
  }
  return failures;
}
}

int TestPreIntegrationTableMethods(int, char*[])
{
  int failures = 0;
  const int n = 128;
  const double lo = -50.0, hi = 300.0;
  for (int variant = 0; variant < 2; ++variant)
  {
    vtkNew<vtkVolumeProperty> property;
    preint_test::MakeSpikyProperty(property, lo, hi, n, variant);
    for (double d : { 0.25, 1.0, 4.0, 16.0 })
    {
      failures += CheckDiagonalAndSymmetry(property, lo, hi, n, d);
      const std::vector<double> exact =
        preint_test::ComputeTable(property, lo, hi, n, d, vtkPreIntegrationTable::Exact);
      const std::vector<double> brute =
        preint_test::ComputeTable(property, lo, hi, n, d, vtkPreIntegrationTable::BruteForce);
      const std::vector<double> integral = preint_test::ComputeTable(
        property, lo, hi, n, d, vtkPreIntegrationTable::IntegralFunctions);
      const preint_test::ErrorStats eb = preint_test::Compare(exact, brute);
      const preint_test::ErrorStats ei = preint_test::Compare(integral, exact);
      double alphaErr = 0.0;
      for (size_t k = 3; k < exact.size(); k += 4)
      {
        alphaErr = std::max(alphaErr, std::abs(exact[k] - integral[k]));
      }
      std::cout << "variant " << variant << " d " << d << ": Exact vs BruteForce max " << eb.Max
                << "; IntegralFunctions vs Exact RMS " << ei.Rms << " max " << ei.Max
                << " (alpha " << alphaErr << ")\n";
      if (!(eb.Max <= 1e-5))
      {
        std::cerr << "FAILED: Exact vs BruteForce " << eb.Max << " > 1e-5 at ";
        preint_test::Describe(std::cerr, eb.MaxIndex, n);
        std::cerr << "\n";
        ++failures;
      }
      if (!(alphaErr <= 1e-5))
      {
        std::cerr << "FAILED: IntegralFunctions alpha differs from Exact by " << alphaErr << "\n";
        ++failures;
      }
    }
  }
  for (double d : { 0.5, 4.0, 40.0 })
  {
    failures += CheckColourOrder(d);
  }
  return failures ? 1 : 0;
}
