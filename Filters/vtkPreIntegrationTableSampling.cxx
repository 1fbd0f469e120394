// Transfer-function sampling (SampledTransferFunction::Build): turns the component-0
// transfer functions of a vtkVolumeProperty into the breakpoints and pieces the
// integrators read (see vtkPreIntegrationTableInternals.h). VTK evaluates the functions;
// this file knows no integrator, no OpenGL and no pipeline.
#include "vtkPreIntegrationTableInternals.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vtkPreIntegrationTableInternals
{
namespace
{

// Mean of -ln(y) over y linear from y0 to y1 (both in (0, 1]).
double MeanMinusLog(double y0, double y1)
{
  const double ym = 0.5 * (y0 + y1);
  const double r = 0.5 * (y1 - y0) / ym;
  if (std::abs(r) < 1e-3)
  {
    // mean of ln(1 + r t), t in [-1, 1], is -(r^2/6 + r^4/20 + r^6/42 + ...)
    const double r2 = r * r;
    return -std::log(ym) + r2 * (1.0 / 6.0 + r2 * (1.0 / 20.0 + r2 / 42.0));
  }
  const double f0 = y0 * std::log(y0) - y0;
  const double f1 = y1 * std::log(y1) - y1;
  return -(f1 - f0) / (y1 - y0);
}

// 1 - alpha, clamped to [lowest, 1] so that tau stays finite.
double Transparency(double a, double lowest)
{
  a = std::isnan(a) ? 0.0 : a;
  return std::max(1.0 - std::min(std::max(a, 0.0), 1.0 - lowest), lowest);
}

// A breakpoint with its values from the left and from the right (equal but at jumps).
struct Breakpoint
{
  double X;
  double AlphaLeft, AlphaRight;
  double ColorLeft[3], ColorRight[3];
};

// The property's component-0 functions and their samples on the uniform grid of
// SubSamples points per table bin, which VTK evaluates in one pass each.
class TransferFunctionSampler
{
public:
  // Takes the functions of the property; returns what is wrong, or an empty string.
  std::string SetProperty(vtkVolumeProperty* property)
  {
    this->Opacity = property->GetScalarOpacity(0);
    if (!this->Opacity || this->Opacity->GetSize() == 0)
    {
      return "the scalar opacity transfer function has no points";
    }
    this->RGB = property->GetColorChannels(0) == 3;
    this->Color = this->RGB ? property->GetRGBTransferFunction(0) : nullptr;
    this->Gray = this->RGB ? nullptr : property->GetGrayTransferFunction(0);
    if ((this->RGB && (!this->Color || this->Color->GetSize() == 0)) ||
      (!this->RGB && (!this->Gray || this->Gray->GetSize() == 0)))
    {
      return this->RGB ? "the color transfer function has no points"
                       : "the gray transfer function has no points";
    }
    return std::string();
  }

  // The uniform grid over [lo, hi] for a table of n values.
  void SampleGrid(double lo, double hi, int n)
  {
    this->TableSize = n;
    this->Lo = lo;
    this->Hi = hi;
    this->GridSize = (n - 1) * SubSamples + 1;
    const int ng = this->GridSize;
    this->Step = (hi - lo) / (ng - 1);
    this->GridAlpha.assign(ng, 0.0);
    this->GridColor.assign(3 * static_cast<size_t>(ng), 0.0);
    this->Opacity->GetTable(lo, hi, ng, this->GridAlpha.data());
    if (this->RGB)
    {
      this->Color->GetTable(lo, hi, ng, this->GridColor.data());
    }
    else
    {
      this->Gray->GetTable(lo, hi, ng, this->GridColor.data(), 3);
      for (int i = 0; i < ng; ++i)
      {
        this->GridColor[3 * i + 1] = this->GridColor[3 * i + 2] = this->GridColor[3 * i];
      }
    }
  }

  // Nodes of both functions, sorted and unique: alpha and colour have kinks, or jumps
  // (duplicate nodes, clamping off), there. Also repairs the grid next to colour nodes.
  std::vector<double> Nodes()
  {
    std::vector<double> nodes;
    double v[6];
    for (int i = 0; i < this->Opacity->GetSize(); ++i)
    {
      this->Opacity->GetNodeValue(i, v);
      nodes.push_back(v[0]);
    }
    const int ng = this->GridSize;
    for (int i = 0, size = this->RGB ? this->Color->GetSize() : this->Gray->GetSize(); i < size;
         ++i)
    {
      if (this->RGB)
      {
        this->Color->GetNodeValue(i, v);
      }
      else
      {
        this->Gray->GetNodeValue(i, v);
      }
      nodes.push_back(v[0]);
      // VTK 9.1's vtkColorTransferFunction::GetTable returns black for a sample exactly at
      // its first node: evaluate the samples next to colour nodes one by one.
      const double g = (v[0] - this->Lo) / this->Step;
      if (this->RGB && g > -1.0 && g < ng)
      {
        for (int k = std::max(0, static_cast<int>(std::floor(g)));
             k <= std::min(ng - 1, static_cast<int>(std::ceil(g))); ++k)
        {
          this->Color->GetColor(this->GridX(k), &this->GridColor[3 * static_cast<size_t>(k)]);
        }
      }
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    return nodes;
  }

  // The grid points and the nodes between them, in order; binStart (size n) receives the
  // breakpoint index of every table value.
  std::vector<Breakpoint> Breakpoints(const std::vector<double>& nodes, std::vector<int>& binStart)
  {
    const int ng = this->GridSize;
    const double tolerance = 1e-9 * this->Step;
    std::vector<Breakpoint> points;
    points.reserve(ng + nodes.size());
    binStart.assign(this->TableSize, 0);
    auto node = std::lower_bound(nodes.begin(), nodes.end(), this->Lo - tolerance);
    for (int i = 0; i < ng; ++i)
    {
      const double x = this->GridX(i);
      if (i % SubSamples == 0)
      {
        binStart[i / SubSamples] = static_cast<int>(points.size());
      }
      Breakpoint bp;
      bp.X = x;
      bp.AlphaLeft = bp.AlphaRight = this->GridAlpha[i];
      std::copy(&this->GridColor[3 * i], &this->GridColor[3 * i] + 3, bp.ColorLeft);
      std::copy(&this->GridColor[3 * i], &this->GridColor[3 * i] + 3, bp.ColorRight);
      if (node != nodes.end() && std::abs(*node - x) <= tolerance)
      {
        this->AtNode(x, bp); // a node on the grid
        ++node;
      }
      points.push_back(bp);
      if (i + 1 == ng)
      {
        break;
      }
      for (; node != nodes.end() && *node < this->GridX(i + 1) - tolerance; ++node)
      {
        this->AtNode(*node, bp);
        points.push_back(bp);
      }
    }
    return points;
  }

  double GetGridAlpha(int i) const { return this->GridAlpha[i]; }
  const double* GetGridColor(int i) const { return &this->GridColor[3 * i]; }

private:
  double GridX(int i) const { return this->Lo + (this->Hi - this->Lo) * i / (this->GridSize - 1); }

  void ColorAt(double x, double c[3]) const
  {
    if (this->RGB)
    {
      this->Color->GetColor(x, c);
    }
    else
    {
      c[0] = c[1] = c[2] = this->Gray->GetValue(x);
    }
  }

  // A node: the one-sided limits, evaluated just left and right of it.
  void AtNode(double x, Breakpoint& bp) const
  {
    const double side = 1e-7 * this->Step;
    bp.X = x;
    bp.AlphaLeft = this->Opacity->GetValue(x - side);
    bp.AlphaRight = this->Opacity->GetValue(x + side);
    this->ColorAt(x - side, bp.ColorLeft);
    this->ColorAt(x + side, bp.ColorRight);
  }

  vtkPiecewiseFunction* Opacity = nullptr;
  bool RGB = true;
  vtkColorTransferFunction* Color = nullptr; // when RGB
  vtkPiecewiseFunction* Gray = nullptr;      // otherwise
  int TableSize = 0;
  double Lo = 0.0;
  double Hi = 1.0;
  int GridSize = 0;
  double Step = 1.0;
  std::vector<double> GridAlpha, GridColor;
};

} // anonymous namespace

//------------------------------------------------------------------------------
std::string SampledTransferFunction::Build(
  vtkVolumeProperty* property, double lo, double hi, int n, double transparencyFloor)
{
  TransferFunctionSampler sampler;
  const std::string problem = sampler.SetProperty(property);
  if (!problem.empty())
  {
    return problem;
  }
  const double u = property->GetScalarOpacityUnitDistance(0);
  if (!std::isfinite(u) || u <= 0.0)
  {
    std::ostringstream msg;
    msg << "ScalarOpacityUnitDistance must be finite and > 0, got " << u;
    return msg.str();
  }

  this->TableSize = n;
  this->Lo = lo;
  this->Hi = hi;
  this->Delta = (hi - lo) / (n - 1);
  sampler.SampleGrid(lo, hi, n);
  const std::vector<double> nodes = sampler.Nodes(); // before the breakpoints: repairs the grid
  const std::vector<Breakpoint> points = sampler.Breakpoints(nodes, this->BinStart);

  // Between two breakpoints alpha_u is linear: the piece's mean tau is exact.
  const size_t pieces = points.size() - 1;
  this->X.resize(points.size());
  this->PieceDepth.resize(pieces);
  this->PieceColor.resize(6 * pieces);
  for (size_t j = 0; j <= pieces; ++j)
  {
    this->X[j] = points[j].X;
  }
  for (size_t j = 0; j < pieces; ++j)
  {
    const Breakpoint& a = points[j];
    const Breakpoint& b = points[j + 1];
    const double meanTau = MeanMinusLog(Transparency(a.AlphaRight, transparencyFloor),
                             Transparency(b.AlphaLeft, transparencyFloor)) /
      u;
    this->PieceDepth[j] = meanTau * (b.X - a.X) / this->Delta;
    std::copy(a.ColorRight, a.ColorRight + 3, &this->PieceColor[6 * j]);
    std::copy(b.ColorLeft, b.ColorLeft + 3, &this->PieceColor[6 * j + 3]);
  }
  // The diagonal: the functions' values at the table values themselves.
  this->NodeTau.resize(n);
  this->NodeColor.resize(3 * static_cast<size_t>(n));
  for (int m = 0; m < n; ++m)
  {
    const int g = m * SubSamples;
    const double clear = Transparency(sampler.GetGridAlpha(g), transparencyFloor);
    this->NodeTau[m] = (0.0 - std::log(clear)) / u; // +0 if clear
    std::copy(sampler.GetGridColor(g), sampler.GetGridColor(g) + 3, &this->NodeColor[3 * m]);
  }
  return std::string();
}

}
