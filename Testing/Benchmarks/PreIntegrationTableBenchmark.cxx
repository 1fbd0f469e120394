// Table build time of vtkPreIntegrationTable for each method and table size.
//
//   PreIntegrationTableBenchmark [--sizes 256,1024,4096] [--runs 11] [--methods all]
//                                [--sample-distance 1] [--max-brute-force 1024]
//                                [--front-weighted 0|1]
//
// Prints one tab-separated line per (method, size): method, N, runs, median ms, min ms,
// max ms (wall clock), median CPU ms (all threads of the process: insensitive to other
// processes' load, so a busy machine shows as wall >> CPU / threads). Each run forces a full re-execution (Modified + Update) of the filter, so it
// includes sampling the transfer functions and allocating the output. With
// --front-weighted 1 the filter also computes the front-weighted table
// (ComputeFrontWeighted) and the method is printed with a "+Front" suffix.
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPreIntegrationTable.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::vector<int> ParseList(const char* s)
{
  std::vector<int> v;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    v.push_back(std::atoi(item.c_str()));
  }
  return v;
}

// A CT-like transfer function: a soft ramp plus two opacity spikes, opaque somewhere
// almost everywhere (the Exact method's cost grows with the opaque part).
void MakeProperty(vtkVolumeProperty* property)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  const double a[][2] = { { 0, 0.0 }, { 60, 0.05 }, { 80, 0.6 }, { 90, 0.1 }, { 170, 0.2 },
    { 180, 0.9 }, { 190, 0.3 }, { 255, 0.5 } };
  for (const auto& p : a)
  {
    opacity->AddPoint(p[0], p[1]);
  }
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0.2, 0.2, 0.2);
  color->AddRGBPoint(80, 1.0, 0.5, 0.2);
  color->AddRGBPoint(180, 0.9, 0.9, 1.0);
  color->AddRGBPoint(255, 1.0, 1.0, 1.0);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
}
}

int main(int argc, char* argv[])
{
  std::vector<int> sizes = { 256, 1024, 4096 };
  std::vector<int> methods = { vtkPreIntegrationTable::Exact,
    vtkPreIntegrationTable::IntegralFunctions, vtkPreIntegrationTable::BruteForce };
  int runs = 11;
  int maxBruteForce = 1024;
  double d = 1.0;
  int frontWeighted = 0;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--sizes"))
    {
      sizes = ParseList(argv[i + 1]);
    }
    else if (!std::strcmp(argv[i], "--runs"))
    {
      runs = std::max(1, std::atoi(argv[i + 1]));
    }
    else if (!std::strcmp(argv[i], "--methods") && std::strcmp(argv[i + 1], "all"))
    {
      methods = ParseList(argv[i + 1]);
    }
    else if (!std::strcmp(argv[i], "--sample-distance"))
    {
      d = std::atof(argv[i + 1]);
    }
    else if (!std::strcmp(argv[i], "--front-weighted"))
    {
      frontWeighted = std::atoi(argv[i + 1]) ? 1 : 0;
    }
    else if (!std::strcmp(argv[i], "--max-brute-force"))
    {
      maxBruteForce = std::atoi(argv[i + 1]);
    }
    else
    {
      std::cerr << "unknown option " << argv[i] << "\n";
      return 2;
    }
  }

  vtkNew<vtkVolumeProperty> property;
  MakeProperty(property);
  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetScalarRange(0, 255);
  table->SetSampleDistance(d);
  table->SetComputeFrontWeighted(frontWeighted);
  const char* suffix = frontWeighted ? "+Front" : "";
  std::cout << "method\tN\truns\tmedian_ms\tmin_ms\tmax_ms\tcpu_ms\n";
  for (int method : methods)
  {
    for (int n : sizes)
    {
      table->SetMethod(method);
      table->SetTableSize(n);
      if (method == vtkPreIntegrationTable::BruteForce && n > maxBruteForce)
      {
        std::cout << table->GetMethodAsString() << suffix << "\t" << n << "\t0\tskipped\t\t\t\n";
        continue;
      }
      table->Update(); // warm-up: allocations, thread pool
      const int r = method == vtkPreIntegrationTable::BruteForce && n >= 1024 ? 10 : runs;
      std::vector<double> ms, cpu;
      for (int i = 0; i < r; ++i)
      {
        table->Modified();
        const std::clock_t c0 = std::clock();
        const auto t0 = std::chrono::steady_clock::now();
        table->Update();
        const auto t1 = std::chrono::steady_clock::now();
        const std::clock_t c1 = std::clock();
        ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        cpu.push_back(1000.0 * (c1 - c0) / CLOCKS_PER_SEC);
      }
      auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
      };
      std::sort(ms.begin(), ms.end());
      std::cout << table->GetMethodAsString() << suffix << "\t" << n << "\t" << r << "\t"
                << median(ms)
                << "\t" << ms.front() << "\t" << ms.back() << "\t" << median(cpu) << std::endl;
    }
  }
  return 0;
}
