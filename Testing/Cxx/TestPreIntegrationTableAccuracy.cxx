// The Exact table against an independent fine quadrature of the slab integrals
// (ReferenceIntegrator: 2000 midpoint steps per entry, its own transfer-function
// evaluation), on narrow spikes whose nodes are >= 4 bins apart.
// Required: RMS <= 2e-4 over all entries and channels, max <= 2e-3 for d = 0.25, 1, 4 and
// <= 5e-3 for d = 16 (unit distance 1).
#include "PreIntegrationTestUtilities.h"

int TestPreIntegrationTableAccuracy(int, char*[])
{
  const int n = 128;
  const double lo = -50.0, hi = 300.0;
  const int steps = 2000;
  int failures = 0;
  for (int variant = 0; variant < 2; ++variant)
  {
    vtkNew<vtkVolumeProperty> property;
    preint_test::MakeSpikyProperty(property, lo, hi, n, variant);
    const preint_test::ReferenceIntegrator reference(property);
    const double distances[] = { 0.25, 1.0, 4.0, 16.0 };
    for (double d : distances)
    {
      if (variant == 1 && (d == 0.25 || d == 4.0))
      {
        continue; // the gray / u = 2.5 variant: two distances suffice
      }
      const std::vector<double> exact =
        preint_test::ComputeTable(property, lo, hi, n, d, vtkPreIntegrationTable::Exact);
      const std::vector<double> ref = reference.Table(lo, hi, n, d, steps);
      if (exact.size() != ref.size())
      {
        std::cerr << "no table for d = " << d << "\n";
        return 1;
      }
      const preint_test::ErrorStats e = preint_test::Compare(exact, ref);
      const double maxAllowed = d >= 16.0 ? 5e-3 : 2e-3;
      std::cout << "variant " << variant << " d " << d << ": Exact vs quadrature RMS " << e.Rms
                << " max " << e.Max << " at ";
      preint_test::Describe(std::cout, e.MaxIndex, n);
      std::cout << "\n";
      if (!(e.Rms <= 2e-4) || !(e.Max <= maxAllowed))
      {
        std::cerr << "FAILED: variant " << variant << " d " << d << " RMS " << e.Rms << " (<= 2e-4)"
                  << " max " << e.Max << " (<= " << maxAllowed << ")\n";
        ++failures;
      }
    }
  }
  return failures ? 1 : 0;
}
