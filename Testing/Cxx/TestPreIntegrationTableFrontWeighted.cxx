// The front-weighted table (ComputeFrontWeighted: "PreIntegrationFront" = C_f, A_f) on
// properties it must have, for every method where they hold: closed forms for constant
// tau and linear colour, zero for a transparent function, 0 <= A_f <= alpha and
// C_f <= C, A_f >= alpha / 2 when tau decreases along the slab, mirror symmetry, the
// composition of two half slabs, the array layout, progress and abort, and bad input still
// an empty output.
#include "PreIntegrationTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkTestErrorObserver.h"

#include <iomanip>
#include <sstream>
#include <string>

namespace
{
int failures = 0;

std::string Num(double v)
{
  std::ostringstream os;
  os << std::setprecision(3) << v;
  return os.str();
}

void Check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok     " : "FAILED ") << what << "\n";
  failures += ok ? 0 : 1;
}

const int Methods[] = { vtkPreIntegrationTable::Exact, vtkPreIntegrationTable::BruteForce,
  vtkPreIntegrationTable::IntegralFunctions };

std::string Name(int method)
{
  return vtkPreIntegrationTable::GetMethodAsString(method);
}

vtkSmartPointer<vtkVolumeProperty> Property(
  vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color, double unit)
{
  auto p = vtkSmartPointer<vtkVolumeProperty>::New();
  p->SetScalarOpacity(opacity);
  p->SetColor(color);
  p->SetScalarOpacityUnitDistance(unit);
  return p;
}

// Constant alpha_u (tau = -ln 0.6 / 0.5), red 1 - s, blue s on [0, 1]. With the colour
// linear along the slab, c(w) = cf + w (cb - cf), and a = d tau:
// A_f = alpha - e1, C_f = cf (alpha - e1) + (cb - cf) (e1 - e2); IntegralFunctions (no
// attenuation inside the slab) A_f = alpha / 2, C_f = alpha (cf / 2 + (cb - cf) / 6).
void ClosedForm()
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.4);
  opacity->AddPoint(1, 0.4);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 0, 0);
  color->AddRGBPoint(1, 0, 0, 1);
  auto property = Property(opacity, color, 0.5);
  const int n = 33;
  for (double d : { 0.3, 3.0 })
  {
    const double a = d * -std::log(0.6) / 0.5;
    const double alpha = -std::expm1(-a);
    const double e1 = alpha / a - std::exp(-a);
    const double e2 = 2.0 / (a * a) - std::exp(-a) * (1.0 + 2.0 / a + 2.0 / (a * a));
    for (int method : Methods)
    {
      const auto t = preint_test::ComputeTables(property, 0.0, 1.0, n, d, method);
      if (t[1].empty())
      {
        Check(false, "closed form: no table for " + Name(method));
        continue;
      }
      const bool engel = method == vtkPreIntegrationTable::IntegralFunctions;
      double err = 0.0;
      for (int j = 0; j < n; ++j)
      {
        for (int i = 0; i < n; ++i)
        {
          const double* f = &t[1][4 * (static_cast<size_t>(j) * n + i)];
          const double cf[2] = { 1.0 - i / (n - 1.0), i / (n - 1.0) }; // red, blue
          const double cb[2] = { 1.0 - j / (n - 1.0), j / (n - 1.0) };
          const bool exact = !engel || i == j; // every method writes the exact diagonal
          const double share = exact ? alpha - e1 : 0.5 * alpha;
          err = std::max(err, std::abs(f[3] - share));
          for (int c = 0; c < 2; ++c)
          {
            const double want = exact ? cf[c] * (alpha - e1) + (cb[c] - cf[c]) * (e1 - e2)
                                      : alpha * (cf[c] / 2 + (cb[c] - cf[c]) / 6);
            err = std::max(err, std::abs(f[2 * c] - want));
          }
          err = std::max(err, std::abs(f[1])); // green is 0
        }
      }
      Check(err <= 1e-6,
        "closed form (constant tau, linear colour) d " + Num(d) + " " + Name(method) +
          ": max error " + Num(err) + " (<= 1e-6)");
    }
  }
}

// Opacity 0 everywhere: nothing is emitted, C_f = A_f = 0 exactly.
void Transparent()
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(255, 0.0);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 0.5, 0);
  color->AddRGBPoint(255, 0, 1, 1);
  auto property = Property(opacity, color, 1.0);
  for (int method : Methods)
  {
    const auto t = preint_test::ComputeTables(property, 0.0, 255.0, 64, 4.0, method);
    double m = t[1].empty() ? 1.0 : 0.0;
    for (double v : t[1])
    {
      m = std::max(m, std::abs(v));
    }
    Check(m == 0.0, "transparent function " + Name(method) + ": max |front| " + Num(m));
  }
}

// On the spiky functions: 0 <= A_f <= alpha, 0 <= C_f <= C (the weight is <= 1), for every
// method; mirror symmetry of a symmetric function (entry (i, n-1-i) = (n-1-i, i)).
void Bounds()
{
  const int n = 64;
  vtkNew<vtkVolumeProperty> property;
  preint_test::MakeSpikyProperty(property, 0.0, 100.0, n, 0);
  for (int method : Methods)
  {
    for (double d : { 1.0, 16.0 })
    {
      const auto t = preint_test::ComputeTables(property, 0.0, 100.0, n, d, method);
      double worst = t[1].empty() ? 1.0 : 0.0, below = 0.0;
      for (size_t e = 0; e < t[1].size(); ++e)
      {
        worst = std::max(worst, t[1][e] - t[0][e]); // C_f <= C, A_f <= alpha
        below = std::min(below, t[1][e]);
      }
      Check(worst <= 1e-7 && below >= -1e-7,
        "bounds " + Name(method) + " d " + Num(d) + ": max(front - table) " +
          Num(worst) + ", min(front) " + Num(below));
    }
  }
  // A symmetric function about 50 on [0, 100], grid nodes at 0, 2, ..., 100.
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> color;
  const double nodes[][4] = { { 0, 0.0, 0.2, 0.3 }, { 21.3, 0.9, 1.0, 0.0 }, { 31, 0.05, 0.0, 1.0 },
    { 44.6, 0.6, 0.5, 0.5 } };
  for (const auto& p : nodes)
  {
    opacity->AddPoint(p[0], p[1]);
    opacity->AddPoint(100 - p[0], p[1]);
    color->AddRGBPoint(p[0], p[2], p[3], 1 - p[2]);
    color->AddRGBPoint(100 - p[0], p[2], p[3], 1 - p[2]);
  }
  auto symmetric = Property(opacity, color, 1.0);
  const int m = 51;
  for (int method : Methods)
  {
    const auto t = preint_test::ComputeTables(symmetric, 0.0, 100.0, m, 4.0, method);
    double err = t[1].empty() ? 1.0 : 0.0;
    for (int i = 0; i < m && !t[1].empty(); ++i)
    {
      const double* x = &t[1][4 * (static_cast<size_t>(m - 1 - i) * m + i)];
      const double* y = &t[1][4 * (static_cast<size_t>(i) * m + (m - 1 - i))];
      for (int c = 0; c < 4; ++c)
      {
        err = std::max(err, std::abs(x[c] - y[c]));
      }
    }
    Check(err <= 1e-6, "mirror symmetry " + Name(method) + ": " + Num(err));
  }
}

// alpha_u increasing with s: a slab from high to low scalars (sf > sb) has tau decreasing
// along it, so its emission density tau T decreases and its front share A_f >= alpha / 2.
void FrontLoaded()
{
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.0);
  opacity->AddPoint(30, 0.02);
  opacity->AddPoint(100, 0.95);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 1, 1, 1);
  auto property = Property(opacity, color, 1.0);
  const int n = 48;
  for (int method : { vtkPreIntegrationTable::Exact, vtkPreIntegrationTable::BruteForce })
  {
    const auto t = preint_test::ComputeTables(property, 0.0, 100.0, n, 8.0, method);
    double worst = t[1].empty() ? -1.0 : 1.0;
    for (int j = 0; j < n && !t[1].empty(); ++j)
    {
      for (int i = j + 1; i < n; ++i) // sf = i > sb = j
      {
        const size_t e = 4 * (static_cast<size_t>(j) * n + i) + 3;
        worst = std::min(worst, t[1][e] - 0.5 * t[0][e]);
      }
    }
    Check(worst >= -1e-7,
      "front-loaded slabs " + Name(method) + ": min(A_f - alpha/2) " + Num(worst));
  }
}

// A slab of length d from i to j (i + j even) is the slab i -> m over m -> j of length
// d / 2 each, m = (i + j) / 2: its weight 1 - w is (1 + (1 - w1)) / 2 on the front half
// and (1 - w2) / 2 on the back half, so F = (C1 + F1) / 2 + (1 - alpha1) F2 / 2 (RGBA,
// C1 = the first table at d / 2, F = front tables). Independent of BruteForce.
void Halves()
{
  const int n = 65;
  vtkNew<vtkVolumeProperty> property;
  preint_test::MakeSpikyProperty(property, 0.0, 64.0, n, 1);
  for (int method : { vtkPreIntegrationTable::Exact, vtkPreIntegrationTable::BruteForce })
  {
    const double d = 6.0;
    const auto whole = preint_test::ComputeTables(property, 0.0, 64.0, n, d, method);
    const auto half = preint_test::ComputeTables(property, 0.0, 64.0, n, d / 2, method);
    double err = whole[1].empty() || half[1].empty() ? 1.0 : 0.0;
    for (int j = 0; j < n && err < 1.0; ++j)
    {
      for (int i = (j % 2); i < n; i += 2)
      {
        const int m = (i + j) / 2;
        const double* w = &whole[1][4 * (static_cast<size_t>(j) * n + i)];
        const double* c1 = &half[0][4 * (static_cast<size_t>(m) * n + i)];
        const double* f1 = &half[1][4 * (static_cast<size_t>(m) * n + i)];
        const double* f2 = &half[1][4 * (static_cast<size_t>(j) * n + m)];
        for (int c = 0; c < 4; ++c)
        {
          const double want = 0.5 * (c1[c] + f1[c]) + 0.5 * (1.0 - c1[3]) * f2[c];
          err = std::max(err, std::abs(w[c] - want));
        }
      }
    }
    Check(err <= 1e-5, "two half slabs compose " + Name(method) + ": " + Num(err));
  }
}

// The array: named, 4 float components, N x N, not the active scalars, absent when off;
// progress rises to 1 and an abort empties the output; bad input with the option on: still
// an error and an empty output.
void Layout()
{
  vtkNew<vtkVolumeProperty> property;
  preint_test::MakeSpikyProperty(property, 0.0, 255.0, 40, 0);
  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetTableSize(40);
  Check(!table->GetComputeFrontWeighted(), "ComputeFrontWeighted is off by default");
  table->Update();
  Check(table->GetOutput()->GetPointData()->GetNumberOfArrays() == 1,
    "option off: one point-data array");
  table->ComputeFrontWeightedOn();
  table->Update();
  vtkPointData* pd = table->GetOutput()->GetPointData();
  auto* f = vtkFloatArray::SafeDownCast(pd->GetArray("PreIntegrationFront"));
  Check(f && f->GetNumberOfComponents() == 4 && f->GetNumberOfTuples() == 40 * 40 &&
      pd->GetNumberOfArrays() == 2 && pd->GetScalars() &&
      std::string(pd->GetScalars()->GetName()) == "PreIntegration",
    "option on: \"PreIntegrationFront\" float RGBA 40 x 40, the active scalars unchanged");
  std::ostringstream print;
  table->Print(print);
  Check(print.str().find("ComputeFrontWeighted: 1") != std::string::npos,
    "PrintSelf shows ComputeFrontWeighted");

  // Progress: N = 1024 runs in 4 batches.
  struct Progress
  {
    int Events = 0;
    double Last = -1.0;
    bool Abort = false;
  } progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject* caller, unsigned long, void* clientData, void* callData) {
    auto* p = static_cast<Progress*>(clientData);
    p->Last = *static_cast<double*>(callData);
    ++p->Events;
    if (p->Abort && p->Last > 0.0)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  });
  table->AddObserver(vtkCommand::ProgressEvent, onProgress);
  table->SetTableSize(1024);
  table->Update();
  Check(progress.Events >= 4 && progress.Last == 1.0 &&
      table->GetOutput()->GetPointData()->GetArray("PreIntegrationFront"),
    "progress with the option on: " + Num(progress.Events) + " events up to " +
      Num(progress.Last));
  progress.Abort = true;
  table->Modified();
  table->Update();
  Check(table->GetOutput()->GetNumberOfPoints() == 0 &&
      table->GetOutput()->GetPointData()->GetNumberOfArrays() == 0,
    "abort with the option on: an empty output");
  table->SetAbortExecute(0);
  table->RemoveObserver(onProgress);
  table->SetTableSize(40);

  vtkNew<vtkTest::ErrorObserver> errors;
  table->AddObserver(vtkCommand::ErrorEvent, errors);
  table->SetSampleDistance(-1.0);
  table->Update();
  Check(errors->GetError() && table->GetOutput()->GetNumberOfPoints() == 0 &&
      table->GetOutput()->GetPointData()->GetNumberOfArrays() == 0,
    "bad input with the option on: an error and an empty output");
}
}

int TestPreIntegrationTableFrontWeighted(int, char*[])
{
  ClosedForm();
  Transparent();
  Bounds();
  FrontLoaded();
  Halves();
  Layout();
  return failures ? 1 : 0;
}
