// Finding the slice files of vtkOIIOImageStackReader: the explicit list, the printf-style
// pattern over a range, the directory listing in natural order (see
// vtkOIIOImageStackFiles.h). Knows no image header, no pixel and no rendering.
#include "vtkOIIOImageStackFiles.h"

#include "vtkStringArray.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

namespace fs = std::filesystem;

namespace
{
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
        result.insert(vtkOIIOImageStackLower(ext));
      }
    }
    return result;
  }();
  return extensions;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkOIIOImageStackFiles::Find(vtkStringArray* names, const char* pattern,
  const int range[2], const char* name, vtkOIIOImageStackInfo& info, std::string& warning,
  vtkOIIOImageStackError& error)
{
  const bool haveNames = names != nullptr;
  const bool havePattern = pattern && *pattern;
  const bool haveName = name && *name;
  bool found = false;
  if (haveNames)
  {
    if (havePattern || haveName)
    {
      warning = std::string("FileNames is set: ignoring") + (havePattern ? " FilePattern" : "") +
        (haveName ? " FileName" : "");
    }
    found = FromNames(names, info, error);
  }
  else if (havePattern)
  {
    if (haveName)
    {
      warning = std::string("FilePattern is set: ignoring FileName ") + name;
    }
    found = FromPattern(pattern, range, info, error);
  }
  else if (haveName)
  {
    found = FromName(name, info, error);
  }
  else
  {
    return error.Fail(vtkErrorCode::NoFileNameError,
      "No input: set FileNames, FilePattern (with FileRange) or FileName");
  }
  if (found && info.Mode != vtkOIIOImageStackReader::MultiImageFileInput)
  {
    info.NumberOfSlices = static_cast<int>(info.Files.size());
  }
  return found;
}

//------------------------------------------------------------------------------
bool vtkOIIOImageStackFiles::FromNames(
  vtkStringArray* names, vtkOIIOImageStackInfo& info, vtkOIIOImageStackError& error)
{
  info.Mode = vtkOIIOImageStackReader::FileNamesInput;
  const vtkIdType n = names->GetNumberOfValues();
  if (n == 0)
  {
    return error.Fail(vtkErrorCode::UserError, "FileNames is an empty list: no slice to read");
  }
  if (n > VTK_INT_MAX)
  {
    return error.Fail(vtkErrorCode::UserError, "FileNames has too many entries (", n, ")");
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const std::string& f = names->GetValue(i);
    if (f.empty())
    {
      return error.Fail(
        vtkErrorCode::NoFileNameError, "FileNames entry ", i, " is an empty file name");
    }
    info.Files.push_back(f);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkOIIOImageStackFiles::FromPattern(const char* pattern, const int range[2],
  vtkOIIOImageStackInfo& info, vtkOIIOImageStackError& error)
{
  info.Mode = vtkOIIOImageStackReader::FilePatternInput;
  FilePatternParts parts;
  std::string why;
  if (!parts.Parse(pattern, why))
  {
    return error.Fail(
      vtkErrorCode::UserError, "FilePattern \"", pattern, "\" is invalid: ", why);
  }
  if (range[0] > range[1])
  {
    return error.Fail(vtkErrorCode::UserError, "FileRange [", range[0], ", ", range[1],
      "] is empty (first > last) for FilePattern \"", pattern, "\"");
  }
  const long long count = static_cast<long long>(range[1]) - range[0] + 1;
  if (count > (1 << 20))
  {
    return error.Fail(vtkErrorCode::UserError, "FileRange [", range[0], ", ", range[1],
      "] asks for ", count, " slices, more than 2^20");
  }
  bool anyExists = false;
  for (int i = range[0];; ++i)
  {
    info.Files.push_back(parts.Format(i));
    std::error_code ec;
    anyExists = anyExists || fs::exists(info.Files.back(), ec);
    if (i == range[1])
    {
      break;
    }
  }
  if (!anyExists)
  {
    return error.Fail(vtkErrorCode::FileNotFoundError, "FilePattern \"", pattern,
      "\" with FileRange [", range[0], ", ", range[1], "] matches no file (first: ",
      info.Files.front(), ", last: ", info.Files.back(), ")");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkOIIOImageStackFiles::FromName(
  const char* name, vtkOIIOImageStackInfo& info, vtkOIIOImageStackError& error)
{
  std::error_code ec;
  const fs::file_status st = fs::status(name, ec);
  if (ec || !fs::exists(st))
  {
    return error.Fail(
      vtkErrorCode::FileNotFoundError, "Cannot read ", name, ": no such file or directory");
  }
  if (fs::is_directory(st))
  {
    return FromDirectory(name, info, error);
  }
  info.Mode = vtkOIIOImageStackReader::MultiImageFileInput;
  info.Files.emplace_back(name);
  return true;
}

//------------------------------------------------------------------------------
// The directory's image files (by the extensions OpenImageIO reads), in natural order.
bool vtkOIIOImageStackFiles::FromDirectory(
  const char* name, vtkOIIOImageStackInfo& info, vtkOIIOImageStackError& error)
{
  info.Mode = vtkOIIOImageStackReader::DirectoryInput;
  const std::set<std::string>& extensions = ImageExtensions();
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(name, ec), end; !ec && it != end; it.increment(ec))
  {
    const fs::path& p = it->path();
    const std::string leaf = p.filename().string();
    std::string ext = p.extension().string();
    std::error_code ec2;
    if (leaf.empty() || leaf[0] == '.' || ext.size() < 2 || !fs::is_regular_file(p, ec2))
    {
      continue;
    }
    if (extensions.count(vtkOIIOImageStackLower(ext.substr(1))))
    {
      names.push_back(leaf);
    }
  }
  if (ec)
  {
    return error.Fail(
      vtkErrorCode::CannotOpenFileError, "Cannot list directory ", name, ": ", ec.message());
  }
  if (names.empty())
  {
    return error.Fail(vtkErrorCode::FileNotFoundError, "Directory ", name,
      " contains no image file (no file with an extension "
      "OpenImageIO reads, such as .png, .tif, .jpg, .exr)");
  }
  std::sort(names.begin(), names.end(), [](const std::string& x, const std::string& y) {
    return NaturalCompare(x.c_str(), y.c_str()) < 0;
  });
  for (const std::string& leaf : names)
  {
    info.Files.push_back((fs::path(name) / leaf).string());
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkOIIOImageStackFiles::NaturalCompare(const char* a, const char* b)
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
