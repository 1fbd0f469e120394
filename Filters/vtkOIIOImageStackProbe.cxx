// Reading and checking the image headers of vtkOIIOImageStackReader with OpenImageIO (see
// vtkOIIOImageStackProbe.h). Reads no pixels and knows no rendering.
#include "vtkOIIOImageStackProbe.h"

#include <cmath>
#include <filesystem>
#include <system_error>

namespace fs = std::filesystem;

//------------------------------------------------------------------------------
// OIIO <-> VTK pixel types. Half floats are read as float (VTK has no half type).
int vtkOIIOImageStackProbe::VTKTypeOf(OIIO::TypeDesc t)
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

//------------------------------------------------------------------------------
OIIO::TypeDesc vtkOIIOImageStackProbe::TypeDescOf(int vtkType)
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

//------------------------------------------------------------------------------
// Opens a file's header. Stored (unassociated) alpha stays as stored: OIIO would
// otherwise premultiply colour channels by alpha.
std::unique_ptr<OIIO::ImageInput> vtkOIIOImageStackProbe::Open(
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

//------------------------------------------------------------------------------
std::string vtkOIIOImageStackProbe::Mismatch(
  const vtkOIIOImageStackInfo& info, const OIIO::ImageSpec& spec)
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
  else if (spec.width != info.Width || spec.height != info.Height)
  {
    why << "its size " << spec.width << "x" << spec.height << " differs from the first slice's "
        << info.Width << "x" << info.Height;
  }
  else if (spec.nchannels != info.Channels)
  {
    why << "it has " << spec.nchannels << " channel(s), the first slice has " << info.Channels;
  }
  else if (spec.format.basetype != info.BaseType)
  {
    why << "its pixel type " << spec.format << " differs from the first slice's "
        << OIIO::TypeDesc(info.BaseType);
  }
  return why.str();
}

//------------------------------------------------------------------------------
bool vtkOIIOImageStackProbe::ReadFirstHeader(vtkOIIOImageStackInfo& info, int component,
  bool useFileSpacing, const double spacing[3], vtkOIIOImageStackError& error)
{
  const std::string& first = info.Files.front();
  std::string why;
  unsigned long code = vtkErrorCode::NoError;
  auto in = Open(first, why, code);
  if (!in)
  {
    return error.Fail(code, "Cannot read ", first, ": ", why);
  }
  const OIIO::ImageSpec spec = in->spec();
  info.FormatName = in->format_name();
  if (spec.deep || spec.depth > 1)
  {
    return error.Fail(vtkErrorCode::FileFormatError, "Cannot read ", first, ": ",
      (spec.deep ? "deep images" : "3D (volume) images"), " are not supported");
  }
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
  {
    return error.Fail(vtkErrorCode::FileFormatError, "Cannot read ", first, ": empty image (",
      spec.width, "x", spec.height, ", ", spec.nchannels, " channels)");
  }
  info.Width = spec.width;
  info.Height = spec.height;
  info.Channels = spec.nchannels;
  info.BaseType = static_cast<OIIO::TypeDesc::BASETYPE>(spec.format.basetype);
  info.VTKType = VTKTypeOf(spec.format);
  if (info.VTKType == VTK_VOID)
  {
    return error.Fail(vtkErrorCode::FileFormatError, "Cannot read ", first,
      ": unsupported pixel type ", spec.format.c_str());
  }
  if (component >= spec.nchannels)
  {
    return error.Fail(vtkErrorCode::UserError, "Component ", component, " requested but ",
      first, " has only ", spec.nchannels, " channel(s)");
  }

  if (info.Mode == vtkOIIOImageStackReader::MultiImageFileInput)
  {
    int n = 1;
    while (in->seek_subimage(n, 0))
    {
      const std::string mismatch = Mismatch(info, in->spec());
      if (!mismatch.empty())
      {
        return error.Fail(vtkErrorCode::FileFormatError, "Cannot read ", first, " subimage ", n,
          ": ", mismatch);
      }
      ++n;
    }
    in->geterror(); // seeking past the last subimage is not an error
    info.NumberOfSlices = n;
  }
  ReadSpacing(info, spec, useFileSpacing, spacing);
  return true;
}

//------------------------------------------------------------------------------
// Physical pixel size (mm) from the first slice, when it records one.
void vtkOIIOImageStackProbe::ReadSpacing(vtkOIIOImageStackInfo& info,
  const OIIO::ImageSpec& spec, bool useFileSpacing, const double spacing[3])
{
  info.Spacing[0] = spacing[0];
  info.Spacing[1] = spacing[1];
  info.Spacing[2] = spacing[2];
  if (useFileSpacing)
  {
    const std::string unit =
      vtkOIIOImageStackLower(spec.get_string_attribute("ResolutionUnit", ""));
    const double mmPerUnit =
      (unit == "in" || unit == "inch") ? 25.4 : (unit == "cm" ? 10.0 : (unit == "mm" ? 1.0 : 0.0));
    const double xres = spec.get_float_attribute("XResolution", 0.0f);
    const double yres = spec.get_float_attribute("YResolution", 0.0f);
    if (mmPerUnit > 0 && xres > 0 && yres > 0 && std::isfinite(xres) && std::isfinite(yres))
    {
      info.Spacing[0] = mmPerUnit / xres;
      info.Spacing[1] = mmPerUnit / yres;
      info.SpacingFromFile = true;
    }
  }
}
