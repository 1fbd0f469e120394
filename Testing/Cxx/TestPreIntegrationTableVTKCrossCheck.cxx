// Cross-check against VTK's own pre-integration, vtkUnstructuredGridPreIntegration (with its
// default integrator, Moreland & Angel's partial pre-integration, non-incremental), on the
// same model and transfer functions.
//
// VTK's integrator takes ScalarOpacity / unit distance as the extinction tau itself and
// interpolates tau linearly between the colour function's nodes. So the test defines tau
// (piecewise linear, coarse nodes shared with the colour function) and gives
// - VTK: opacity nodes tau * u at those nodes;
// - vtkPreIntegrationTable: alpha_u = 1 - exp(-tau u) at nodes every 0.02 scalar units.
// VTK indexes its table like ours (IntegrationTableScalarResolution R values over the
// scalars' range); lengths are l * MaxLength / (LengthResolution - 1) with MaxLength the
// largest cell diagonal of the mapper's input, here one line cell of length 2 d, so entry
// l = 1 is the slab of length d.
// VTK evaluates its colour integral through a 512 x 512 Psi table: its colour is good to a
// few 1e-3 (measured max 3.1e-3 at d = 4), its opacity is exact.
#include "PreIntegrationTestUtilities.h"

#include "vtkDoubleArray.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridPreIntegration.h"
#include "vtkUnstructuredGridVolumeRayCastMapper.h"
#include "vtkVolume.h"

int TestPreIntegrationTableVTKCrossCheck(int, char*[])
{
  const int n = 128; // VTK's default IntegrationTableScalarResolution
  const double lo = 0.0, hi = 127.0, u = 1.0;
  // tau (per unit length) and colour at shared nodes
  const double nodes[][5] = { { 0, 0.0, 0.1, 0.2, 0.9 }, { 30, 0.0, 1, 0, 0 },
    { 34.5, 2.0, 0, 1, 0 }, { 39, 0.0, 0, 0, 1 }, { 60, 0.1, 1, 1, 0 }, { 64, 0.8, 0, 1, 1 },
    { 68, 0.1, 1, 0, 1 }, { 100, 0.05, 1, 1, 1 }, { 127, 0.3, 0.5, 0.5, 0.5 } };
  const int count = sizeof(nodes) / sizeof(nodes[0]);
  auto tauAt = [&](double x) {
    for (int i = 1; i < count; ++i)
    {
      if (x <= nodes[i][0])
      {
        const double t = (x - nodes[i - 1][0]) / (nodes[i][0] - nodes[i - 1][0]);
        return (1 - t) * nodes[i - 1][1] + t * nodes[i][1];
      }
    }
    return nodes[count - 1][1];
  };

  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> vtkOpacity;
  for (const auto& p : nodes)
  {
    color->AddRGBPoint(p[0], p[2], p[3], p[4]);
    vtkOpacity->AddPoint(p[0], p[1] * u);
  }
  vtkNew<vtkPiecewiseFunction> ourOpacity;
  for (int i = 0; i <= 50 * 127; ++i)
  {
    const double x = lo + i * 0.02;
    ourOpacity->AddPoint(x, 1.0 - std::exp(-tauAt(x) * u));
  }
  vtkNew<vtkVolumeProperty> vtkProperty;
  vtkProperty->SetColor(color);
  vtkProperty->SetScalarOpacity(vtkOpacity);
  vtkProperty->SetScalarOpacityUnitDistance(u);
  vtkNew<vtkVolumeProperty> ourProperty;
  ourProperty->SetColor(color);
  ourProperty->SetScalarOpacity(ourOpacity);
  ourProperty->SetScalarOpacityUnitDistance(u);

  const preint_test::ReferenceIntegrator reference(ourProperty);
  int failures = 0;
  for (double d : { 1.0, 4.0, 16.0 })
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(2 * d, 0, 0);
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    vtkIdType ids[2] = { 0, 1 };
    grid->InsertNextCell(VTK_LINE, 2, ids);
    vtkNew<vtkUnstructuredGridVolumeRayCastMapper> mapper;
    mapper->SetInputData(grid);
    vtkNew<vtkVolume> volume;
    volume->SetMapper(mapper);
    volume->SetProperty(vtkProperty);
    vtkNew<vtkDoubleArray> scalars;
    scalars->InsertNextValue(lo);
    scalars->InsertNextValue(hi);
    vtkNew<vtkUnstructuredGridPreIntegration> vtkTable;
    vtkTable->SetIntegrationTableScalarResolution(n);
    vtkTable->SetIntegrationTableLengthResolution(3);
    vtkTable->IncrementalPreIntegrationOff();
    vtkTable->Initialize(volume, scalars);

    const std::vector<double> ours =
      preint_test::ComputeTable(ourProperty, lo, hi, n, d, vtkPreIntegrationTable::Exact);
    if (ours.empty())
    {
      std::cerr << "no table\n";
      return 1;
    }
    std::vector<double> theirs(ours.size());
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const float* e = vtkTable->GetIndexedTableEntry(i, j, 1);
        std::copy(e, e + 4, &theirs[4 * (static_cast<size_t>(j) * n + i)]);
      }
    }
    const preint_test::ErrorStats e = preint_test::Compare(ours, theirs);
    double alphaErr = 0.0;
    for (size_t k = 3; k < ours.size(); k += 4)
    {
      alphaErr = std::max(alphaErr, std::abs(ours[k] - theirs[k]));
    }
    // Who is off at the worst disagreement: compare both to the independent quadrature.
    const size_t entry = e.MaxIndex / 4;
    double ref[4];
    reference.Slab(lo + (entry % n) * (hi - lo) / (n - 1), lo + (entry / n) * (hi - lo) / (n - 1),
      d, 20000, ref);
    const double oursOff = std::abs(ours[e.MaxIndex] - ref[e.MaxIndex % 4]);
    const double theirsOff = std::abs(theirs[e.MaxIndex] - ref[e.MaxIndex % 4]);
    std::cout << "d " << d << ": vs vtkUnstructuredGridPreIntegration RMS " << e.Rms << " max "
              << e.Max << " at ";
    preint_test::Describe(std::cout, e.MaxIndex, n);
    std::cout << ", alpha max " << alphaErr << "; there, quadrature - ours " << oursOff
              << ", quadrature - VTK " << theirsOff << "\n";
    if (!(alphaErr <= 1e-4) || !(e.Rms <= 1e-3) || !(e.Max <= 1e-2) || !(oursOff < theirsOff))
    {
      std::cerr << "FAILED: d " << d << " alpha " << alphaErr << " (<= 1e-4), RMS " << e.Rms
                << " (<= 1e-3), max " << e.Max << " (<= 1e-2), ours closer to the model: "
                << (oursOff < theirsOff) << "\n";
      ++failures;
    }
  }
  return failures ? 1 : 0;
}
