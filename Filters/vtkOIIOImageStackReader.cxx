#include "vtkOIIOImageStackReader.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace
{
// ---------------------------------------------------------------------------------------
// OIIO <-> VTK pixel types. Half floats are read as float (VTK has no half type).
int VTKTypeOf(OIIO::TypeDesc t)
{
  switch (t.basetype)
  {
    case OIIO::TypeDesc::UINT8:
      return VTK_UNSIGNED_CHAR;
    case OIIO::TypeDesc::INT8:
      return VTK_SIGNED_CHAR;
    case OIIO::TypeDesc::UINT16:
      return VTK_UNSIGNED_SHORT;
    case OIIO::TypeDesc::INT16:
      return VTK_SHORT;
    case OIIO::TypeDesc::UINT32:
      return VTK_UNSIGNED_INT;
    case OIIO::TypeDesc::INT32:
      return VTK_INT;
    case OIIO::TypeDesc::UINT64:
      return VTK_UNSIGNED_LONG_LONG;
    case OIIO::TypeDesc::INT64:
      return VTK_LONG_LONG;
    case OIIO::TypeDesc::HALF:
    case OIIO::TypeDesc::FLOAT:
      return VTK_FLOAT;
    case OIIO::TypeDesc::DOUBLE:
      return VTK_DOUBLE;
    default:
      return VTK_VOID;
  }
}

OIIO::TypeDesc TypeDescOf(int vtkType)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      return OIIO::TypeDesc::UINT8;
    case VTK_SIGNED_CHAR:
      return OIIO::TypeDesc::INT8;
    case VTK_UNSIGNED_SHORT:
      return OIIO::TypeDesc::UINT16;
    case VTK_SHORT:
      return OIIO::TypeDesc::INT16;
    case VTK_UNSIGNED_INT:
      return OIIO::TypeDesc::UINT32;
    case VTK_INT:
      return OIIO::TypeDesc::INT32;
    case VTK_UNSIGNED_LONG_LONG:
      return OIIO::TypeDesc::UINT64;
    case VTK_LONG_LONG:
      return OIIO::TypeDesc::INT64;
    case VTK_FLOAT:
      return OIIO::TypeDesc::FLOAT;
    case VTK_DOUBLE:
      return OIIO::TypeDesc::DOUBLE;
    default:
      return OIIO::TypeDesc::UNKNOWN;
  }
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Opens a file's header. Stored (unassociated) alpha stays as stored: OIIO would
// otherwise premultiply colour channels by alpha.
std::unique_ptr<OIIO::ImageInput> OpenImage(
  const std::string& file, std::string& why, unsigned long& code)
{
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st))
  {
    why = "no such file";
    code = vtkErrorCode::FileNotFoundError;
    return nullptr;
  }
  if (fs::is_directory(st))
  {
    why = "is a directory, not an image file";
    code = vtkErrorCode::CannotOpenFileError;
    return nullptr;
  }
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(file, &config);
  if (!in)
  {
    code = vtkErrorCode::UnrecognizedFileTypeError;
    why = OIIO::geterror();
    if (why.empty())
    {
      why = "OpenImageIO cannot read it";
    }
  }
  return in;
}

// A pattern "pre%04dpost" split into its literal parts and one integer conversion.
struct FilePatternParts
{
  std::string Prefix, Conversion, Suffix;
  char Kind = 'd';

  bool Parse(const std::string& pattern, std::string& why)
  {
    bool found = false;
    std::string* part = &this->Prefix;
    for (size_t i = 0; i < pattern.size(); ++i)
    {
      if (pattern[i] != '%')
      {
        *part += pattern[i];
        continue;
      }
      if (i + 1 < pattern.size() && pattern[i + 1] == '%')
      {
        *part += '%';
        ++i;
        continue;
      }
      size_t j = i + 1;
      while (j < pattern.size() && std::strchr("0-+ ", pattern[j]))
      {
        ++j;
      }
      while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])))
      {
        ++j;
      }
      if (j < pattern.size() && pattern[j] == '.')
      {
        ++j;
        while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])))
        {
          ++j;
        }
      }
      if (j >= pattern.size() || !std::strchr("diu", pattern[j]))
      {
        why = "only integer conversions (%d, %i, %u with flags and width) are allowed, found '" +
          pattern.substr(i, j + 1 - i) + "'";
        return false;
      }
      if (found)
      {
        why = "it has more than one conversion";
        return false;
      }
      if (j - i > 8)
      {
        why = "the conversion '" + pattern.substr(i, j + 1 - i) + "' is too wide";
        return false;
      }
      found = true;
      this->Conversion = pattern.substr(i, j + 1 - i);
      this->Kind = pattern[j];
      part = &this->Suffix;
      i = j;
    }
    if (!found)
    {
      why = "it has no integer conversion such as %d or %04d";
      return false;
    }
    return true;
  }

  std::string Format(int value) const
  {
    char buf[64];
    if (this->Kind == 'u')
    {
      std::snprintf(buf, sizeof(buf), this->Conversion.c_str(), static_cast<unsigned>(value));
    }
    else
    {
      std::snprintf(buf, sizeof(buf), this->Conversion.c_str(), value);
    }
    return this->Prefix + buf + this->Suffix;
  }
};

// Extensions of the formats OpenImageIO reads ("tif", "png", ...). Formats that are not
// slice images (video, the null and terminal pseudo-formats) are left out.
const std::set<std::string>& ImageExtensions()
{
  static const std::set<std::string> extensions = [] {
    std::set<std::string> result;
    std::stringstream formats(OIIO::get_string_attribute("extension_list"));
    std::string entry;
    while (std::getline(formats, entry, ';'))
    {
      const size_t colon = entry.find(':');
      if (colon == std::string::npos)
      {
        continue;
      }
      const std::string format = entry.substr(0, colon);
      if (format == "ffmpeg" || format == "null" || format == "term")
      {
        continue;
      }
      std::stringstream exts(entry.substr(colon + 1));
      std::string ext;
      while (std::getline(exts, ext, ','))
      {
        result.insert(Lower(ext));
      }
    }
    return result;
  }();
  return extensions;
}

// Copies the rows [y0, y1] x columns [x0, x1] of one slice from the OIIO buffer (the file
// rows [rowBegin, ...), full width, nch channels) into the output, choosing components.
template <typename T>
void CopySlice(const T* buffer, int width, int height, int nch, int rowBegin, bool lowerLeft,
  int mode, const int ext[6], T* out, int outComps)
{
  const int nx = ext[1] - ext[0] + 1;
  for (int y = ext[2]; y <= ext[3]; ++y)
  {
    const int row = lowerLeft ? y : height - 1 - y;
    const T* src = buffer + (static_cast<size_t>(row - rowBegin) * width + ext[0]) * nch;
    T* dst = out + static_cast<size_t>(y - ext[2]) * nx * outComps;
    if (mode == vtkOIIOImageStackReader::Luminance && nch >= 3)
    {
      for (int x = 0; x < nx; ++x, src += nch)
      {
        const double v = 0.2126 * static_cast<double>(src[0]) +
          0.7152 * static_cast<double>(src[1]) + 0.0722 * static_cast<double>(src[2]);
        if (std::numeric_limits<T>::is_integer)
        {
          const double r = std::round(v);
          dst[x] = static_cast<T>(
            std::min(std::max(r, static_cast<double>(std::numeric_limits<T>::lowest())),
              static_cast<double>(std::numeric_limits<T>::max())));
        }
        else
        {
          dst[x] = static_cast<T>(v);
        }
      }
    }
    else
    {
      // The buffer holds exactly the channels wanted.
      std::copy(src, src + static_cast<size_t>(nx) * nch, dst);
    }
  }
}
} // namespace

// -----------------------------------------------------------------------------------------
struct vtkOIIOImageStackReader::vtkInternals
{
  int Mode = NoInput;
  std::vector<std::string> Files; // one per slice, or the one multi-image file
  int NumberOfSlices = 0;
  // The first slice's header: every slice must match it.
  int Width = 0;
  int Height = 0;
  int Channels = 0;
  OIIO::TypeDesc::BASETYPE BaseType = OIIO::TypeDesc::UNKNOWN;
  int VTKType = VTK_VOID;
  std::string FormatName;
  bool SpacingFromFile = false;
  double Spacing[3] = { 1, 1, 1 };
  bool Valid = false;

  void Reset() { *this = vtkInternals(); }

  std::string SliceName(int k) const
  {
    if (k < 0 || k >= this->NumberOfSlices)
    {
      return std::string();
    }
    if (this->Mode == MultiImageFileInput)
    {
      return this->Files[0] + "[subimage " + std::to_string(k) + "]";
    }
    return this->Files[k];
  }

  // Empty when the slice's header matches the first slice's, else the reason.
  std::string Mismatch(const OIIO::ImageSpec& spec) const
  {
    std::ostringstream why;
    if (spec.deep)
    {
      why << "deep images are not supported";
    }
    else if (spec.depth > 1)
    {
      why << "3D (volume) images are not supported";
    }
    else if (spec.width != this->Width || spec.height != this->Height)
    {
      why << "its size " << spec.width << "x" << spec.height << " differs from the first slice's "
          << this->Width << "x" << this->Height;
    }
    else if (spec.nchannels != this->Channels)
    {
      why << "it has " << spec.nchannels << " channel(s), the first slice has " << this->Channels;
    }
    else if (spec.format.basetype != this->BaseType)
    {
      why << "its pixel type " << spec.format << " differs from the first slice's "
          << OIIO::TypeDesc(this->BaseType);
    }
    return why.str();
  }
};

vtkStandardNewMacro(vtkOIIOImageStackReader);

//------------------------------------------------------------------------------
vtkOIIOImageStackReader::vtkOIIOImageStackReader()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkOIIOImageStackReader::~vtkOIIOImageStackReader()
{
  this->SetFileName(nullptr);
  this->SetFilePattern(nullptr);
  this->SetFileNames(nullptr);
}

//------------------------------------------------------------------------------
void vtkOIIOImageStackReader::SetFileNames(vtkStringArray* names)
{
  if (names == this->FileNames)
  {
    return;
  }
  if (this->FileNames)
  {
    this->FileNames->UnRegister(this);
  }
  this->FileNames = names;
  if (this->FileNames)
  {
    this->FileNames->Register(this);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkOIIOImageStackReader::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->FileNames)
  {
    t = std::max(t, this->FileNames->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackReader::GetInputMode() const
{
  return this->Internals->Mode;
}

const char* vtkOIIOImageStackReader::GetInputModeAsString() const
{
  switch (this->Internals->Mode)
  {
    case FileNamesInput:
      return "FileNames";
    case FilePatternInput:
      return "FilePattern";
    case DirectoryInput:
      return "Directory";
    case MultiImageFileInput:
      return "MultiImageFile";
    default:
      return "None";
  }
}

int vtkOIIOImageStackReader::GetNumberOfSlices() const
{
  return this->Internals->Valid ? this->Internals->NumberOfSlices : 0;
}

int vtkOIIOImageStackReader::GetNumberOfFileChannels() const
{
  return this->Internals->Valid ? this->Internals->Channels : 0;
}

const char* vtkOIIOImageStackReader::GetFileFormatName() const
{
  return this->Internals->FormatName.c_str();
}

bool vtkOIIOImageStackReader::GetSpacingFromFile() const
{
  return this->Internals->Valid && this->Internals->SpacingFromFile;
}

std::string vtkOIIOImageStackReader::GetSliceName(int k) const
{
  return this->Internals->Valid ? this->Internals->SliceName(k) : std::string();
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackReader::NaturalCompare(const char* a, const char* b)
{
  if (!a || !b)
  {
    return a == b ? 0 : (a ? 1 : -1);
  }
  const auto isDigit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  const char* pa = a;
  const char* pb = b;
  while (*pa && *pb)
  {
    if (isDigit(*pa) && isDigit(*pb))
    {
      // Compare digit runs by value: skip leading zeros, then longer is larger.
      const char* sa = pa;
      const char* sb = pb;
      while (*sa == '0')
      {
        ++sa;
      }
      while (*sb == '0')
      {
        ++sb;
      }
      const char* ea = sa;
      const char* eb = sb;
      while (isDigit(*ea))
      {
        ++ea;
      }
      while (isDigit(*eb))
      {
        ++eb;
      }
      if (ea - sa != eb - sb)
      {
        return (ea - sa) < (eb - sb) ? -1 : 1;
      }
      const int c = std::strncmp(sa, sb, static_cast<size_t>(ea - sa));
      if (c != 0)
      {
        return c < 0 ? -1 : 1;
      }
      pa = ea;
      pb = eb;
    }
    else
    {
      const int ca = std::tolower(static_cast<unsigned char>(*pa));
      const int cb = std::tolower(static_cast<unsigned char>(*pb));
      if (ca != cb)
      {
        return ca < cb ? -1 : 1;
      }
      ++pa;
      ++pb;
    }
  }
  if (*pa || *pb)
  {
    return *pa ? 1 : -1;
  }
  const int c = std::strcmp(a, b);
  return c < 0 ? -1 : (c > 0 ? 1 : 0);
}

//------------------------------------------------------------------------------
// Resolves the input into Internals->Files / Mode / NumberOfSlices (no pixels read).
bool vtkOIIOImageStackReader::BuildSliceList()
{
  vtkInternals& internals = *this->Internals;
  const bool haveNames = this->FileNames != nullptr;
  const bool havePattern = this->FilePattern && *this->FilePattern;
  const bool haveName = this->FileName && *this->FileName;

  if (haveNames)
  {
    if (havePattern || haveName)
    {
      vtkWarningMacro("FileNames is set: ignoring" << (havePattern ? " FilePattern" : "")
                                                   << (haveName ? " FileName" : ""));
    }
    internals.Mode = FileNamesInput;
    const vtkIdType n = this->FileNames->GetNumberOfValues();
    if (n == 0)
    {
      this->SetErrorCode(vtkErrorCode::UserError);
      vtkErrorMacro("FileNames is an empty list: no slice to read");
      return false;
    }
    if (n > VTK_INT_MAX)
    {
      this->SetErrorCode(vtkErrorCode::UserError);
      vtkErrorMacro("FileNames has too many entries (" << n << ")");
      return false;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      const std::string& f = this->FileNames->GetValue(i);
      if (f.empty())
      {
        this->SetErrorCode(vtkErrorCode::NoFileNameError);
        vtkErrorMacro("FileNames entry " << i << " is an empty file name");
        return false;
      }
      internals.Files.push_back(f);
    }
  }
  else if (havePattern)
  {
    if (haveName)
    {
      vtkWarningMacro("FilePattern is set: ignoring FileName " << this->FileName);
    }
    internals.Mode = FilePatternInput;
    FilePatternParts parts;
    std::string why;
    if (!parts.Parse(this->FilePattern, why))
    {
      this->SetErrorCode(vtkErrorCode::UserError);
      vtkErrorMacro("FilePattern \"" << this->FilePattern << "\" is invalid: " << why);
      return false;
    }
    if (this->FileRange[0] > this->FileRange[1])
    {
      this->SetErrorCode(vtkErrorCode::UserError);
      vtkErrorMacro("FileRange [" << this->FileRange[0] << ", " << this->FileRange[1]
                                  << "] is empty (first > last) for FilePattern \""
                                  << this->FilePattern << "\"");
      return false;
    }
    const long long count = static_cast<long long>(this->FileRange[1]) - this->FileRange[0] + 1;
    if (count > (1 << 20))
    {
      this->SetErrorCode(vtkErrorCode::UserError);
      vtkErrorMacro("FileRange [" << this->FileRange[0] << ", " << this->FileRange[1]
                                  << "] asks for " << count << " slices, more than 2^20");
      return false;
    }
    bool anyExists = false;
    for (int i = this->FileRange[0];; ++i)
    {
      internals.Files.push_back(parts.Format(i));
      std::error_code ec;
      anyExists = anyExists || fs::exists(internals.Files.back(), ec);
      if (i == this->FileRange[1])
      {
        break;
      }
    }
    if (!anyExists)
    {
      this->SetErrorCode(vtkErrorCode::FileNotFoundError);
      vtkErrorMacro("FilePattern \"" << this->FilePattern << "\" with FileRange ["
                                     << this->FileRange[0] << ", " << this->FileRange[1]
                                     << "] matches no file (first: " << internals.Files.front()
                                     << ", last: " << internals.Files.back() << ")");
      return false;
    }
  }
  else if (haveName)
  {
    std::error_code ec;
    const fs::file_status st = fs::status(this->FileName, ec);
    if (ec || !fs::exists(st))
    {
      this->SetErrorCode(vtkErrorCode::FileNotFoundError);
      vtkErrorMacro("Cannot read " << this->FileName << ": no such file or directory");
      return false;
    }
    if (fs::is_directory(st))
    {
      internals.Mode = DirectoryInput;
      const std::set<std::string>& extensions = ImageExtensions();
      std::vector<std::string> names;
      for (fs::directory_iterator it(this->FileName, ec), end; !ec && it != end; it.increment(ec))
      {
        const fs::path& p = it->path();
        const std::string leaf = p.filename().string();
        std::string ext = p.extension().string();
        std::error_code ec2;
        if (leaf.empty() || leaf[0] == '.' || ext.size() < 2 || !fs::is_regular_file(p, ec2))
        {
          continue;
        }
        if (extensions.count(Lower(ext.substr(1))))
        {
          names.push_back(leaf);
        }
      }
      if (ec)
      {
        this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
        vtkErrorMacro("Cannot list directory " << this->FileName << ": " << ec.message());
        return false;
      }
      if (names.empty())
      {
        this->SetErrorCode(vtkErrorCode::FileNotFoundError);
        vtkErrorMacro("Directory " << this->FileName
                                   << " contains no image file (no file with an extension "
                                      "OpenImageIO reads, such as .png, .tif, .jpg, .exr)");
        return false;
      }
      std::sort(names.begin(), names.end(), [](const std::string& x, const std::string& y) {
        return NaturalCompare(x.c_str(), y.c_str()) < 0;
      });
      for (const std::string& leaf : names)
      {
        internals.Files.push_back((fs::path(this->FileName) / leaf).string());
      }
    }
    else
    {
      internals.Mode = MultiImageFileInput;
      internals.Files.emplace_back(this->FileName);
    }
  }
  else
  {
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    vtkErrorMacro("No input: set FileNames, FilePattern (with FileRange) or FileName");
    return false;
  }
  if (internals.Mode != MultiImageFileInput)
  {
    internals.NumberOfSlices = static_cast<int>(internals.Files.size());
  }
  return true;
}

//------------------------------------------------------------------------------
// Reads the first slice's header (for a multi-image file: every subimage's header).
bool vtkOIIOImageStackReader::ReadFirstHeader()
{
  vtkInternals& internals = *this->Internals;
  const std::string& first = internals.Files.front();
  std::string why;
  unsigned long code = vtkErrorCode::NoError;
  auto in = OpenImage(first, why, code);
  if (!in)
  {
    this->SetErrorCode(code);
    vtkErrorMacro("Cannot read " << first << ": " << why);
    return false;
  }
  const OIIO::ImageSpec spec = in->spec();
  internals.FormatName = in->format_name();
  if (spec.deep || spec.depth > 1)
  {
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    vtkErrorMacro("Cannot read " << first << ": "
                                 << (spec.deep ? "deep images" : "3D (volume) images")
                                 << " are not supported");
    return false;
  }
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
  {
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    vtkErrorMacro("Cannot read " << first << ": empty image (" << spec.width << "x"
                                 << spec.height << ", " << spec.nchannels << " channels)");
    return false;
  }
  internals.Width = spec.width;
  internals.Height = spec.height;
  internals.Channels = spec.nchannels;
  internals.BaseType = static_cast<OIIO::TypeDesc::BASETYPE>(spec.format.basetype);
  internals.VTKType = VTKTypeOf(spec.format);
  if (internals.VTKType == VTK_VOID)
  {
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    vtkErrorMacro("Cannot read " << first << ": unsupported pixel type " << spec.format.c_str());
    return false;
  }
  if (this->Component >= spec.nchannels)
  {
    this->SetErrorCode(vtkErrorCode::UserError);
    vtkErrorMacro("Component " << this->Component << " requested but " << first << " has only "
                               << spec.nchannels << " channel(s)");
    return false;
  }

  if (internals.Mode == MultiImageFileInput)
  {
    int n = 1;
    while (in->seek_subimage(n, 0))
    {
      const std::string mismatch = internals.Mismatch(in->spec());
      if (!mismatch.empty())
      {
        this->SetErrorCode(vtkErrorCode::FileFormatError);
        vtkErrorMacro("Cannot read " << first << " subimage " << n << ": " << mismatch);
        return false;
      }
      ++n;
    }
    in->geterror(); // seeking past the last subimage is not an error
    internals.NumberOfSlices = n;
  }

  // Physical pixel size (mm) from the first slice, when it records one.
  internals.Spacing[0] = this->DataSpacing[0];
  internals.Spacing[1] = this->DataSpacing[1];
  internals.Spacing[2] = this->DataSpacing[2];
  if (this->UseFileSpacing)
  {
    const std::string unit = Lower(spec.get_string_attribute("ResolutionUnit", ""));
    const double mmPerUnit =
      (unit == "in" || unit == "inch") ? 25.4 : (unit == "cm" ? 10.0 : (unit == "mm" ? 1.0 : 0.0));
    const double xres = spec.get_float_attribute("XResolution", 0.0f);
    const double yres = spec.get_float_attribute("YResolution", 0.0f);
    if (mmPerUnit > 0 && xres > 0 && yres > 0 && std::isfinite(xres) && std::isfinite(yres))
    {
      internals.Spacing[0] = mmPerUnit / xres;
      internals.Spacing[1] = mmPerUnit / yres;
      internals.SpacingFromFile = true;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInternals& internals = *this->Internals;
  internals.Reset();
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->BuildSliceList() || !this->ReadFirstHeader())
  {
    // Reported by the error message and GetErrorCode(); the output is an empty image with
    // an empty whole extent, which downstream filters handle, so the request succeeds
    // (returning 0 would only add the executive's dump of the request).
    const int mode = internals.Mode;
    internals.Reset();
    internals.Mode = mode;
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), empty, 6);
    outInfo->Set(vtkDataObject::SPACING(), this->DataSpacing, 3);
    outInfo->Set(vtkDataObject::ORIGIN(), this->DataOrigin, 3);
    // Downstream filters ask for a scalar type even of an empty image.
    vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 1);
    if (vtkImageData* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 1;
  }
  internals.Valid = true;

  const int whole[6] = { 0, internals.Width - 1, 0, internals.Height - 1, 0,
    internals.NumberOfSlices - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole, 6);
  outInfo->Set(vtkDataObject::SPACING(), internals.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), this->DataOrigin, 3);
  const int comps = this->Component == AllChannels ? internals.Channels : 1;
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, internals.VTKType, comps);
  outInfo->Set(CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No output image data object");
    return 0;
  }
  if (!this->Internals->Valid)
  {
    output->Initialize(); // RequestInformation failed and said why
    return 1;
  }
  this->SetErrorCode(vtkErrorCode::NoError);

  int ext[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
  const int whole[6] = { 0, this->Internals->Width - 1, 0, this->Internals->Height - 1, 0,
    this->Internals->NumberOfSlices - 1 };
  for (int i = 0; i < 3; ++i)
  {
    ext[2 * i] = std::max(ext[2 * i], whole[2 * i]);
    ext[2 * i + 1] = std::min(ext[2 * i + 1], whole[2 * i + 1]);
  }
  this->AllocateOutputData(output, outInfo, ext);
  output->SetSpacing(this->Internals->Spacing);
  output->SetOrigin(this->DataOrigin);
  if (vtkDataArray* scalars = output->GetPointData()->GetScalars())
  {
    scalars->SetName("ImageFile");
  }
  if (ext[0] > ext[1] || ext[2] > ext[3] || ext[4] > ext[5])
  {
    return 1; // an empty request
  }
  if (!this->ReadSlices(output, ext))
  {
    // The whole extent promised data that is not there: fail the request so that
    // downstream filters do not run on it (the executive reports the failed request too).
    output->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkOIIOImageStackReader::ReadSlices(vtkImageData* output, const int ext[6])
{
  const vtkInternals& internals = *this->Internals;
  const int nch = internals.Channels;
  int chBegin = 0;
  int chEnd = nch;
  if (this->Component >= 0)
  {
    chBegin = this->Component;
    chEnd = this->Component + 1;
  }
  else if (this->Component == Luminance)
  {
    chEnd = nch >= 3 ? 3 : 1;
  }
  const int nread = chEnd - chBegin;
  const int outComps = output->GetNumberOfScalarComponents();
  const int vtkType = internals.VTKType;
  const OIIO::TypeDesc format = TypeDescOf(vtkType);

  // File rows covering the requested y range.
  const int H = internals.Height;
  const int rowBegin = this->FileLowerLeft ? ext[2] : H - 1 - ext[3];
  const int rowEnd = (this->FileLowerLeft ? ext[3] : H - 1 - ext[2]) + 1;
  std::vector<unsigned char> buffer(static_cast<size_t>(rowEnd - rowBegin) * internals.Width *
    nread * format.size());

  const size_t sliceValues =
    static_cast<size_t>(ext[1] - ext[0] + 1) * (ext[3] - ext[2] + 1) * outComps;
  char* outBase = static_cast<char*>(output->GetScalarPointer());
  const int elementSize = output->GetScalarSize();

  std::unique_ptr<OIIO::ImageInput> multi;
  if (internals.Mode == MultiImageFileInput)
  {
    std::string why;
    unsigned long code = vtkErrorCode::NoError;
    multi = OpenImage(internals.Files[0], why, code);
    if (!multi)
    {
      this->SetErrorCode(code);
      vtkErrorMacro("Cannot read " << internals.Files[0] << ": " << why);
      return false;
    }
  }

  const int count = ext[5] - ext[4] + 1;
  for (int z = ext[4]; z <= ext[5]; ++z)
  {
    if (this->GetAbortExecute())
    {
      output->Initialize(); // no half-filled volume
      return true;
    }
    const std::string name = internals.SliceName(z);
    std::unique_ptr<OIIO::ImageInput> own;
    OIIO::ImageInput* in = multi.get();
    int subimage = 0;
    OIIO::ImageSpec spec;
    if (multi)
    {
      subimage = z;
      if (!multi->seek_subimage(subimage, 0))
      {
        this->SetErrorCode(vtkErrorCode::FileFormatError);
        vtkErrorMacro("Cannot read " << name << ": " << multi->geterror());
        return false;
      }
      spec = multi->spec();
    }
    else
    {
      std::string why;
      unsigned long code = vtkErrorCode::NoError;
      own = OpenImage(name, why, code);
      if (!own)
      {
        this->SetErrorCode(code);
        vtkErrorMacro("Cannot read slice " << z << ", " << name << ": " << why);
        return false;
      }
      in = own.get();
      spec = in->spec();
    }
    const std::string mismatch = internals.Mismatch(spec);
    if (!mismatch.empty())
    {
      this->SetErrorCode(vtkErrorCode::FileFormatError);
      vtkErrorMacro("Slice " << z << ", " << name << " does not match the first slice "
                             << internals.SliceName(0) << ": " << mismatch);
      return false;
    }
    // Some readers (TIFF) return success on a truncated file but leave an error message.
    const bool ok = in->read_scanlines(subimage, 0, spec.y + rowBegin, spec.y + rowEnd, spec.z,
      chBegin, chEnd, format, buffer.data());
    if (!ok || in->has_error())
    {
      const std::string why = in->geterror();
      this->SetErrorCode(vtkErrorCode::FileFormatError);
      vtkErrorMacro("Cannot read slice " << z << ", " << name << ": "
                                         << (why.empty() ? "read error" : why));
      return false;
    }
    void* out = outBase + (z - ext[4]) * sliceValues * elementSize;
    switch (vtkType)
    {
      vtkTemplateMacro(CopySlice<VTK_TT>(reinterpret_cast<const VTK_TT*>(buffer.data()),
        internals.Width, H, nread, rowBegin, this->FileLowerLeft != 0, this->Component, ext,
        static_cast<VTK_TT*>(out), outComps));
    }
    this->UpdateProgress(static_cast<double>(z - ext[4] + 1) / count);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkOIIOImageStackReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileNames: ";
  if (this->FileNames)
  {
    os << this->FileNames->GetNumberOfValues() << " file(s)\n";
  }
  else
  {
    os << "(none)\n";
  }
  os << indent << "FilePattern: " << (this->FilePattern ? this->FilePattern : "(none)") << "\n";
  os << indent << "FileRange: " << this->FileRange[0] << " " << this->FileRange[1] << "\n";
  os << indent << "Component: " << this->Component
     << (this->Component == Luminance ? " (luminance)"
                                      : (this->Component == AllChannels ? " (all channels)" : ""))
     << "\n";
  os << indent << "FileLowerLeft: " << this->FileLowerLeft << "\n";
  os << indent << "DataSpacing: " << this->DataSpacing[0] << " " << this->DataSpacing[1] << " "
     << this->DataSpacing[2] << "\n";
  os << indent << "DataOrigin: " << this->DataOrigin[0] << " " << this->DataOrigin[1] << " "
     << this->DataOrigin[2] << "\n";
  os << indent << "UseFileSpacing: " << this->UseFileSpacing << "\n";
  os << indent << "InputMode: " << this->GetInputModeAsString() << "\n";
  os << indent << "NumberOfSlices: " << this->GetNumberOfSlices() << "\n";
  os << indent << "NumberOfFileChannels: " << this->GetNumberOfFileChannels() << "\n";
  os << indent << "FileFormatName: " << this->GetFileFormatName() << "\n";
}
