// A real 16-bit CT volume (prone.mha from the project's data directory, read with
// vtkMetaImageReader) written by vtkTIFFWriter as a directory of 16-bit TIFF slices and as
// one multi-page TIFF, read back by vtkOIIOImageStackReader: identical voxels and extent,
// x/y spacing from the files' resolution tags; slices 100..109 stream with the other files
// deleted. Skipped (exit 77) when the data directory is absent:
// $PREINTEGRATION_DATA_DIR, else <repo>/../shared/data.
#include "vtkExtractVOI.h"
#include "vtkImageData.h"
#include "vtkMetaImageReader.h"
#include "vtkNew.h"
#include "vtkOIIOImageStackReader.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTIFFWriter.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

namespace
{
const int SKIP = 77;

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::string DataDir()
{
  if (const char* env = std::getenv("PREINTEGRATION_DATA_DIR"))
  {
    return env;
  }
  if (const char* repo = std::getenv("PREINTEGRATION_REPO_DIR"))
  {
    return std::string(repo) + "/../shared/data";
  }
  return "../shared/data";
}

// Voxels of slices [z0, z1] of a equal those of b (same type and x/y size).
bool SameVoxels(vtkImageData* a, vtkImageData* b, int z0, int z1)
{
  const int* e = b->GetExtent();
  const size_t sliceBytes =
    static_cast<size_t>(e[1] - e[0] + 1) * (e[3] - e[2] + 1) * b->GetScalarSize();
  const char* pa = static_cast<const char*>(a->GetScalarPointer(e[0], e[2], z0));
  const char* pb = static_cast<const char*>(b->GetScalarPointer(e[0], e[2], z0));
  for (int z = z0; z <= z1; ++z)
  {
    if (std::memcmp(pa, pb, sliceBytes) != 0)
    {
      std::cerr << "slice " << z << " differs\n";
      return false;
    }
    pa += sliceBytes;
    pb += sliceBytes;
  }
  return true;
}
} // namespace

int TestOIIOImageStackReaderCT(int argc, char* argv[])
{
  namespace fs = std::filesystem;
  const std::string volumeFile = DataDir() + "/prone.mha";
  if (!fs::exists(volumeFile))
  {
    std::cout << "SKIP: " << volumeFile
              << " not found (real CT data is not part of the repository; set "
                 "PREINTEGRATION_DATA_DIR to a directory holding prone.mha)\n";
    return SKIP;
  }
  char* tmp =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir = std::string(tmp) + "/OIIOImageStackReaderCT";
  delete[] tmp;
  fs::remove_all(dir);
  fs::create_directories(dir);

  vtkNew<vtkMetaImageReader> mha;
  mha->SetFileName(volumeFile.c_str());
  mha->Update();
  vtkImageData* ct = mha->GetOutput();
  if (ct->GetScalarType() != VTK_UNSIGNED_SHORT || ct->GetNumberOfPoints() == 0)
  {
    std::cerr << volumeFile << " is not a 16-bit volume (" << ct->GetScalarTypeAsString() << ")\n";
    return 1;
  }
  int ext[6];
  ct->GetExtent(ext);
  const double* spacing = ct->GetSpacing();

  // One 16-bit TIFF per slice (2D images: vtkTIFFWriter stores them upright), numbered
  // without padding so that the directory needs natural order.
  auto start = std::chrono::steady_clock::now();
  const std::string stackDir = dir + "/stack";
  fs::create_directories(stackDir);
  vtkNew<vtkExtractVOI> slice;
  slice->SetInputData(ct);
  vtkNew<vtkTIFFWriter> writer;
  writer->SetInputConnection(slice->GetOutputPort());
  writer->SetCompressionToNoCompression();
  for (int z = ext[4]; z <= ext[5]; ++z)
  {
    slice->SetVOI(ext[0], ext[1], ext[2], ext[3], z, z);
    writer->SetFileName((stackDir + "/prone_" + std::to_string(z - ext[4]) + ".tif").c_str());
    writer->Write();
  }
  // And the whole volume as one multi-page TIFF (pages stored bottom row first).
  vtkNew<vtkTIFFWriter> pagesWriter;
  pagesWriter->SetInputData(ct);
  pagesWriter->SetFileName((dir + "/prone_pages.tif").c_str());
  pagesWriter->SetCompressionToNoCompression();
  pagesWriter->Write();
  std::cout << "wrote " << (ext[5] - ext[4] + 1) << " 16-bit TIFF slices and a multi-page TIFF in "
            << Seconds(start) << " s\n";

  for (int multiPage = 0; multiPage < 2; ++multiPage)
  {
    vtkNew<vtkOIIOImageStackReader> reader;
    vtkNew<vtkTest::ErrorObserver> errors;
    reader->AddObserver(vtkCommand::ErrorEvent, errors);
    reader->SetFileName(multiPage ? (dir + "/prone_pages.tif").c_str() : stackDir.c_str());
    reader->SetFileLowerLeft(multiPage);
    // x/y must come from the files: vtkTIFFWriter records the spacing as a resolution
    // in pixels per cm. z is the reader's DataSpacing.
    reader->SetDataSpacing(1.0, 1.0, spacing[2]);
    reader->SetDataOrigin(ct->GetOrigin());
    start = std::chrono::steady_clock::now();
    reader->Update();
    const double readSeconds = Seconds(start);
    const char* what = multiPage ? "multi-page TIFF" : "TIFF stack";
    if (errors->GetError())
    {
      std::cerr << what << ": read errors: " << errors->GetErrorMessage() << "\n";
      return 1;
    }
    vtkImageData* out = reader->GetOutput();
    std::cout << what << ": read " << reader->GetNumberOfSlices() << " slices ("
              << out->GetNumberOfPoints() << " voxels) in " << readSeconds << " s\n";

    int got[6];
    out->GetExtent(got);
    for (int i = 0; i < 6; ++i)
    {
      if (got[i] != ext[i] - (i >= 4 ? ext[4] : 0))
      {
        std::cerr << what << ": extent differs at " << i << ": " << got[i] << " vs " << ext[i]
                  << "\n";
        return 1;
      }
    }
    if (out->GetScalarType() != VTK_UNSIGNED_SHORT)
    {
      std::cerr << what << ": scalar type " << out->GetScalarTypeAsString() << "\n";
      return 1;
    }
    const double* s = out->GetSpacing();
    for (int i = 0; i < 3; ++i)
    {
      if (std::abs(s[i] - spacing[i]) > 1e-6 * spacing[i])
      {
        std::cerr << what << ": spacing[" << i << "] " << s[i] << " vs " << spacing[i] << "\n";
        return 1;
      }
    }
    if (!reader->GetSpacingFromFile())
    {
      std::cerr << what << ": x/y spacing did not come from the file\n";
      return 1;
    }
    if (ext[4] != 0 || !SameVoxels(out, ct, 0, ext[5]))
    {
      std::cerr << what << ": voxels differ\n";
      return 1;
    }
  }

  // Streaming on real data: only slices 100..109 (the other files are gone).
  for (int z = ext[4]; z <= ext[5]; ++z)
  {
    if (z < 100 || z > 109)
    {
      fs::remove(stackDir + "/prone_" + std::to_string(z) + ".tif");
    }
  }
  vtkNew<vtkOIIOImageStackReader> part;
  vtkNew<vtkTest::ErrorObserver> errors;
  part->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkStringArray> names;
  for (int z = ext[4]; z <= ext[5]; ++z)
  {
    names->InsertNextValue(stackDir + "/prone_" + std::to_string(z) + ".tif");
  }
  names->SetValue(0, stackDir + "/prone_100.tif"); // the header comes from the first file
  part->SetFileNames(names);
  const int sub[6] = { ext[0], ext[1], ext[2], ext[3], 100, 109 };
  part->UpdateExtent(sub);
  if (errors->GetError() || part->GetOutput()->GetExtent()[4] != 100 ||
    !SameVoxels(part->GetOutput(), ct, 100, 109))
  {
    std::cerr << "sub-extent 100..109 wrong: " << errors->GetErrorMessage() << "\n";
    return 1;
  }
  fs::remove_all(dir); // 30 MB
  return 0;
}
