// Reading the pixels of vtkOIIOImageStackReader's slices: the update extent's rows and
// channels, slice by slice, converted into the output (see vtkOIIOImageStackSlices.h).
// Knows no rendering, and not how the slices were found.
#include "vtkOIIOImageStackSlices.h"

#include "vtkAlgorithm.h"
#include "vtkImageData.h"
#include "vtkOIIOImageStackProbe.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace
{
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

//------------------------------------------------------------------------------
bool vtkOIIOImageStackSlices::Read(const vtkOIIOImageStackInfo& info, int component,
  bool lowerLeft, vtkImageData* output, const int ext[6], vtkAlgorithm* reader,
  vtkOIIOImageStackError& error)
{
  const int nch = info.Channels;
  int chBegin = 0;
  int chEnd = nch;
  if (component >= 0)
  {
    chBegin = component;
    chEnd = component + 1;
  }
  else if (component == vtkOIIOImageStackReader::Luminance)
  {
    chEnd = nch >= 3 ? 3 : 1;
  }
  const int nread = chEnd - chBegin;
  const int outComps = output->GetNumberOfScalarComponents();
  const int vtkType = info.VTKType;
  const OIIO::TypeDesc format = vtkOIIOImageStackProbe::TypeDescOf(vtkType);

  // File rows covering the requested y range.
  const int H = info.Height;
  const int rowBegin = lowerLeft ? ext[2] : H - 1 - ext[3];
  const int rowEnd = (lowerLeft ? ext[3] : H - 1 - ext[2]) + 1;
  std::vector<unsigned char> buffer(static_cast<size_t>(rowEnd - rowBegin) * info.Width *
    nread * format.size());

  const size_t sliceValues =
    static_cast<size_t>(ext[1] - ext[0] + 1) * (ext[3] - ext[2] + 1) * outComps;
  char* outBase = static_cast<char*>(output->GetScalarPointer());
  const int elementSize = output->GetScalarSize();

  std::unique_ptr<OIIO::ImageInput> multi;
  if (info.Mode == vtkOIIOImageStackReader::MultiImageFileInput)
  {
    std::string why;
    unsigned long code = vtkErrorCode::NoError;
    multi = vtkOIIOImageStackProbe::Open(info.Files[0], why, code);
    if (!multi)
    {
      return error.Fail(code, "Cannot read ", info.Files[0], ": ", why);
    }
  }

  const int count = ext[5] - ext[4] + 1;
  for (int z = ext[4]; z <= ext[5]; ++z)
  {
    if (reader->GetAbortExecute())
    {
      output->Initialize(); // no half-filled volume
      return true;
    }
    const std::string name = info.SliceName(z);
    std::unique_ptr<OIIO::ImageInput> own;
    OIIO::ImageInput* in = multi.get();
    int subimage = 0;
    OIIO::ImageSpec spec;
    if (multi)
    {
      subimage = z;
      if (!multi->seek_subimage(subimage, 0))
      {
        return error.Fail(
          vtkErrorCode::FileFormatError, "Cannot read ", name, ": ", multi->geterror());
      }
      spec = multi->spec();
    }
    else
    {
      std::string why;
      unsigned long code = vtkErrorCode::NoError;
      own = vtkOIIOImageStackProbe::Open(name, why, code);
      if (!own)
      {
        return error.Fail(code, "Cannot read slice ", z, ", ", name, ": ", why);
      }
      in = own.get();
      spec = in->spec();
    }
    const std::string mismatch = vtkOIIOImageStackProbe::Mismatch(info, spec);
    if (!mismatch.empty())
    {
      return error.Fail(vtkErrorCode::FileFormatError, "Slice ", z, ", ", name,
        " does not match the first slice ", info.SliceName(0), ": ", mismatch);
    }
    // Some readers (TIFF) return success on a truncated file but leave an error message.
    const bool ok = in->read_scanlines(subimage, 0, spec.y + rowBegin, spec.y + rowEnd, spec.z,
      chBegin, chEnd, format, buffer.data());
    if (!ok || in->has_error())
    {
      const std::string why = in->geterror();
      return error.Fail(vtkErrorCode::FileFormatError, "Cannot read slice ", z, ", ", name, ": ",
        (why.empty() ? "read error" : why));
    }
    void* out = outBase + (z - ext[4]) * sliceValues * elementSize;
    switch (vtkType)
    {
      vtkTemplateMacro(CopySlice<VTK_TT>(reinterpret_cast<const VTK_TT*>(buffer.data()),
        info.Width, H, nread, rowBegin, lowerLeft, component, ext,
        static_cast<VTK_TT*>(out), outComps));
    }
    reader->UpdateProgress(static_cast<double>(z - ext[4] + 1) / count);
  }
  return true;
}
