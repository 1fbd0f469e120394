// vtkOIIOImageStackReader against VTK's own writers: a 16-bit PNG stack (vtkPNGWriter)
// read by pattern, by reversed list and by directory, and a float multi-page TIFF
// (vtkTIFFWriter, bottom-up pages) read by file name, all voxel-exact; streaming of
// a sub-extent with a slice outside it deleted (one progress event per slice read); and
// errors that name the file, with an empty output.
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkExtractVOI.h"
#include "vtkErrorCode.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOIIOImageStackReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTIFFWriter.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const int NX = 48, NY = 32, NZ = 10;

#define CHECK(cond, msg)                                                                           \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << "FAIL (line " << __LINE__ << "): " << msg << "\n";                              \
      return false;                                                                                \
    }                                                                                              \
  } while (false)

// A volume whose every voxel differs, so any misplaced row, column or slice shows.
vtkSmartPointer<vtkImageData> MakeVolume(int type)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetExtent(0, NX - 1, 0, NY - 1, 0, NZ - 1);
  image->AllocateScalars(type, 1);
  vtkDataArray* a = image->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    a->SetTuple1(i, type == VTK_FLOAT ? -0.5 * i + 0.25 : 3 * i + 1);
  }
  return image;
}

// Slices [z0, z1] of a compare to slice zOffset + (z - z0) (or reversed) of b.
bool SameSlices(vtkImageData* got, vtkImageData* want, int z0, int z1, bool reversed,
  const char* what)
{
  int ext[6];
  got->GetExtent(ext);
  CHECK(got->GetNumberOfPoints() > 0, what << ": empty output");
  CHECK(ext[0] == 0 && ext[1] == NX - 1 && ext[2] == 0 && ext[3] == NY - 1 && ext[4] == z0 &&
      ext[5] == z1,
    what << ": extent " << ext[4] << ".." << ext[5]);
  CHECK(got->GetScalarType() == want->GetScalarType(),
    what << ": scalar type " << got->GetScalarTypeAsString());
  CHECK(got->GetNumberOfScalarComponents() == 1, what << ": components");
  for (int z = z0; z <= z1; ++z)
  {
    const int wz = reversed ? NZ - 1 - z : z;
    for (int y = 0; y < NY; ++y)
    {
      for (int x = 0; x < NX; ++x)
      {
        const double g = got->GetScalarComponentAsDouble(x, y, z, 0);
        const double w = want->GetScalarComponentAsDouble(x, y, wz, 0);
        CHECK(g == w, what << ": voxel " << x << "," << y << "," << z << " is " << g << ", want "
                           << w);
      }
    }
  }
  return true;
}

bool Run(const std::string& tmp)
{
  namespace fs = std::filesystem;
  const std::string dir = tmp + "/OIIOImageStackReaderCxx";
  fs::remove_all(dir);
  fs::create_directories(dir + "/png");

  // 16-bit PNG stack written by VTK: png/slice_000.png ... slice_009.png, one slice at a
  // time by file name. (Not FilePrefix + FilePattern "%s_%03d.png": VTK 9.7's vtkPNGWriter
  // hands a printf pattern to std::format unconverted, vtkImageWriter's own conversion
  // skipped, and writes one file named "%s_%03d.png" in the working directory.)
  auto u16 = MakeVolume(VTK_UNSIGNED_SHORT);
  vtkNew<vtkExtractVOI> slice;
  slice->SetInputData(u16);
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(slice->GetOutputPort());
  for (int z = 0; z < NZ; ++z)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "/png/slice_%03d.png", z);
    slice->SetVOI(0, NX - 1, 0, NY - 1, z, z);
    png->SetFileName((dir + name).c_str());
    png->Write();
  }

  // By pattern: VTK's writers store the picture upright, so the default orientation
  // (FileLowerLeft off) must reproduce the volume exactly.
  vtkNew<vtkOIIOImageStackReader> reader;
  vtkNew<vtkTest::ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  reader->SetFilePattern((dir + "/png/slice_%03d.png").c_str());
  reader->SetFileRange(0, NZ - 1);
  reader->Update();
  CHECK(!errors->GetError(), "pattern: " << errors->GetErrorMessage());
  CHECK(reader->GetErrorCode() == vtkErrorCode::NoError, "pattern: error code set");
  if (!SameSlices(reader->GetOutput(), u16, 0, NZ - 1, false, "pattern"))
  {
    return false;
  }
  CHECK(reader->GetInputMode() == vtkOIIOImageStackReader::FilePatternInput, "pattern mode");
  std::ostringstream printed;
  reader->Print(printed);
  CHECK(printed.str().find("NumberOfSlices: 10") != std::string::npos, "PrintSelf");

  // A reversed explicit list.
  vtkNew<vtkStringArray> names;
  for (int k = NZ - 1; k >= 0; --k)
  {
    char leaf[64];
    std::snprintf(leaf, sizeof(leaf), "/png/slice_%03d.png", k);
    names->InsertNextValue(dir + leaf);
  }
  vtkNew<vtkOIIOImageStackReader> listReader;
  listReader->AddObserver(vtkCommand::ErrorEvent, errors);
  listReader->SetFileNames(names);
  listReader->Update();
  CHECK(!errors->GetError(), "list: " << errors->GetErrorMessage());
  if (!SameSlices(listReader->GetOutput(), u16, 0, NZ - 1, true, "reversed list"))
  {
    return false;
  }

  // The directory.
  vtkNew<vtkOIIOImageStackReader> dirReader;
  dirReader->AddObserver(vtkCommand::ErrorEvent, errors);
  dirReader->SetFileName((dir + "/png").c_str());
  dirReader->Update();
  CHECK(!errors->GetError(), "directory: " << errors->GetErrorMessage());
  CHECK(dirReader->GetInputMode() == vtkOIIOImageStackReader::DirectoryInput, "directory mode");
  if (!SameSlices(dirReader->GetOutput(), u16, 0, NZ - 1, false, "directory"))
  {
    return false;
  }

  // A float multi-page TIFF written by VTK. vtkTIFFWriter stores a 3D volume's pages
  // bottom row first while tagging them top-left (its 2D images are upright), so this one
  // needs FileLowerLeft.
  auto f32 = MakeVolume(VTK_FLOAT);
  vtkNew<vtkTIFFWriter> tiff;
  tiff->SetInputData(f32);
  tiff->SetFileName((dir + "/float_pages.tif").c_str());
  tiff->SetCompressionToNoCompression();
  tiff->SetFileDimensionality(3); // one file, one page per slice
  tiff->Write();
  vtkNew<vtkOIIOImageStackReader> pages;
  pages->AddObserver(vtkCommand::ErrorEvent, errors);
  pages->SetFileName((dir + "/float_pages.tif").c_str());
  pages->FileLowerLeftOn();
  pages->Update();
  CHECK(!errors->GetError(), "multi-page: " << errors->GetErrorMessage());
  CHECK(pages->GetInputMode() == vtkOIIOImageStackReader::MultiImageFileInput, "multi mode");
  if (!SameSlices(pages->GetOutput(), f32, 0, NZ - 1, false, "float multi-page TIFF"))
  {
    return false;
  }

  // Streaming: slices 3..5 only, with slice 8 gone; progress 1/3, 2/3, 1 for them.
  fs::remove(dir + "/png/slice_008.png");
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject* caller, unsigned long, void* client, void*) {
    static_cast<std::vector<double>*>(client)->push_back(
      static_cast<vtkAlgorithm*>(caller)->GetProgress());
  });
  vtkNew<vtkOIIOImageStackReader> streamed;
  streamed->AddObserver(vtkCommand::ErrorEvent, errors);
  streamed->AddObserver(vtkCommand::ProgressEvent, onProgress);
  streamed->SetFilePattern((dir + "/png/slice_%03d.png").c_str());
  streamed->SetFileRange(0, NZ - 1);
  const int sub[6] = { 0, NX - 1, 0, NY - 1, 3, 5 };
  streamed->UpdateExtent(sub);
  CHECK(!errors->GetError(), "sub-extent: " << errors->GetErrorMessage());
  if (!SameSlices(streamed->GetOutput(), u16, 3, 5, false, "sub-extent"))
  {
    return false;
  }
  int inner = 0;
  for (double p : progress)
  {
    inner += (p > 0 && p < 1) ? 1 : 0;
    CHECK(p == 0 || p == 1 || std::abs(p - 1.0 / 3) < 1e-12 || std::abs(p - 2.0 / 3) < 1e-12,
      "unexpected progress " << p);
  }
  CHECK(inner == 2, "expected 2 intermediate progress events, got " << inner);

  // Asking for everything reaches the deleted slice: the error names it, output empty,
  // and the pipeline request fails (its executive says so).
  vtkNew<vtkTest::ErrorObserver> executiveErrors;
  streamed->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executiveErrors);
  streamed->UpdateWholeExtent();
  CHECK(executiveErrors->GetError(), "the failed read did not fail the request");
  CHECK(errors->GetError(), "no error for the deleted slice");
  CHECK(errors->GetErrorMessage().find("slice_008.png") != std::string::npos,
    "error does not name the file: " << errors->GetErrorMessage());
  CHECK(streamed->GetOutput()->GetNumberOfPoints() == 0, "output not empty after the error");
  errors->Clear();

  // A missing file and an empty list.
  vtkNew<vtkOIIOImageStackReader> bad;
  bad->AddObserver(vtkCommand::ErrorEvent, errors);
  const std::string missing = dir + "/no_such_slice.png";
  bad->SetFileName(missing.c_str());
  bad->Update();
  CHECK(errors->GetError() && errors->GetErrorMessage().find(missing) != std::string::npos,
    "missing file: " << errors->GetErrorMessage());
  CHECK(bad->GetOutput()->GetNumberOfPoints() == 0, "missing file: output not empty");
  CHECK(bad->GetErrorCode() == vtkErrorCode::FileNotFoundError,
    "missing file: error code " << bad->GetErrorCode());
  errors->Clear();
  vtkNew<vtkStringArray> none;
  bad->SetFileNames(none);
  bad->Update();
  CHECK(errors->GetError() && errors->GetErrorMessage().find("empty list") != std::string::npos,
    "empty list: " << errors->GetErrorMessage());
  CHECK(bad->GetOutput()->GetNumberOfPoints() == 0, "empty list: output not empty");
  return true;
}
} // namespace

int TestOIIOImageStackReader(int argc, char* argv[])
{
  char* tmp =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir(tmp);
  delete[] tmp;
  return Run(dir) ? 0 : 1;
}
