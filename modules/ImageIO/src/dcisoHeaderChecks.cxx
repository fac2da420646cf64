#include "dcisoHeaderChecks.h"

#include "dcisoAtomicOutput.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace dciso
{
namespace
{
std::runtime_error Refused(const std::string & why)
{
  return std::runtime_error(why);
}

std::string Trim(const std::string & s)
{
  const auto first = s.find_first_not_of(" \t\r");
  const auto last = s.find_last_not_of(" \t\r");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::vector<std::string> Tokens(const std::string & s)
{
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string t; in >> t;)
  {
    out.push_back(t);
  }
  return out;
}

/** A number as NRRD and MetaImage write them; "nan" and "inf" included. */
double Number(const std::string & token)
{
  char * end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  return end == token.c_str() ? std::nan("") : v;
}

/** The data file holds `have` bytes where `need` are announced: refuse when it is short. */
void CheckDataLength(std::uintmax_t have, std::uintmax_t need)
{
  if (have < need)
  {
    throw Refused("its data ends after " + std::to_string(have) + " of " + std::to_string(need) + " bytes");
  }
}

std::uintmax_t ProductOf(const std::vector<std::string> & sizes)
{
  std::uintmax_t n = sizes.empty() ? 0 : 1;
  for (const auto & s : sizes)
  {
    n *= std::uintmax_t(std::max(0.0, Number(s)));
  }
  return n;
}

std::size_t NrrdTypeSize(std::string type)
{
  type = Lower(Trim(type));
  static const std::map<std::string, std::size_t> sizes{ { "uchar", 1 },
                                                         { "unsigned char", 1 },
                                                         { "uint8", 1 },
                                                         { "uint8_t", 1 },
                                                         { "char", 1 },
                                                         { "int8", 1 },
                                                         { "int8_t", 1 },
                                                         { "signed char", 1 },
                                                         { "short", 2 },
                                                         { "short int", 2 },
                                                         { "signed short", 2 },
                                                         { "signed short int", 2 },
                                                         { "int16", 2 },
                                                         { "int16_t", 2 },
                                                         { "ushort", 2 },
                                                         { "unsigned short", 2 },
                                                         { "unsigned short int", 2 },
                                                         { "uint16", 2 },
                                                         { "uint16_t", 2 },
                                                         { "int", 4 },
                                                         { "signed int", 4 },
                                                         { "int32", 4 },
                                                         { "int32_t", 4 },
                                                         { "uint", 4 },
                                                         { "unsigned int", 4 },
                                                         { "uint32", 4 },
                                                         { "uint32_t", 4 },
                                                         { "longlong", 8 },
                                                         { "long long", 8 },
                                                         { "int64", 8 },
                                                         { "int64_t", 8 },
                                                         { "ulonglong", 8 },
                                                         { "unsigned long long", 8 },
                                                         { "uint64", 8 },
                                                         { "uint64_t", 8 },
                                                         { "float", 4 },
                                                         { "double", 8 } };
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

/** NRRD: line lengths, spacings, space directions, and the length of raw data. */
void CheckNrrd(const std::string & path, bool detachedHeader)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD", 0) != 0)
  {
    return; // not a NRRD header: ITK says so
  }
  std::map<std::string, std::string> fields;
  std::size_t number = 1;
  while (std::getline(in, line))
  {
    ++number;
    const std::size_t length = line.size();
    line = Trim(line);
    if (line.empty())
    {
      break; // the end of the header; the data follow
    }
    const auto colon = line.find(':');
    if (line[0] == '#' || (colon != std::string::npos && line.compare(colon, 2, ":=") == 0))
    {
      continue; // comments and key/value pairs: NrrdIO keeps them as they are, at any length
    }
    if (length > MaximumNrrdHeaderLine)
    {
      throw Refused("its header line " + std::to_string(number) + " has " + std::to_string(length) +
                    " characters; a field line of more than " + std::to_string(MaximumNrrdHeaderLine) +
                    " is refused (ITK 5.2 crashes on a long one it cannot parse)");
    }
    if (colon == std::string::npos)
    {
      continue;
    }
    fields[Lower(Trim(line.substr(0, colon)))] = Trim(line.substr(colon + 1));
  }
  const std::uintmax_t headerEnd = in.good() ? std::uintmax_t(in.tellg()) : fs::file_size(path);
  const auto spacings = Tokens(fields["spacings"]);
  for (std::size_t axis = 0; spacings.size() == 3 && axis < 3; ++axis)
  {
    const double s = Number(spacings[axis]);
    if (!std::isfinite(s) || !(s > 0))
    {
      throw Refused("its spacing on axis " + std::to_string(axis) + " is '" + spacings[axis] +
                    "'; it must be finite and positive");
    }
  }
  std::istringstream directions(fields["space directions"]);
  std::size_t axis = 0;
  for (std::string vector; directions >> vector; ++axis)
  {
    if (vector == "none")
    {
      continue;
    }
    std::replace_if(
      vector.begin(), vector.end(), [](char c) { return c == '(' || c == ')' || c == ','; }, ' ');
    double length = 0;
    for (const auto & component : Tokens(vector))
    {
      const double c = Number(component);
      if (!std::isfinite(c))
      {
        throw Refused("its space direction of axis " + std::to_string(axis) + " holds '" + component +
                      "'; it must be finite");
      }
      length += c * c;
    }
    if (!(length > 0))
    {
      throw Refused("its space direction of axis " + std::to_string(axis) + " is zero: no spacing");
    }
  }
  const std::string encoding = Lower(fields["encoding"]);
  const std::size_t typeSize = NrrdTypeSize(fields["type"]);
  if (encoding != "raw" || typeSize == 0 || fields.count("line skip") || fields.count("lineskip"))
  {
    return; // compressed or text data: their readers report short data themselves
  }
  const std::uintmax_t need = ProductOf(Tokens(fields["sizes"])) * typeSize;
  const std::string data = fields.count("data file") ? fields["data file"] : fields["datafile"];
  const double skip = fields.count("byte skip") ? Number(fields["byte skip"]) : 0.0;
  if (!(skip >= 0))
  {
    return; // -1: the data are the file's last bytes, wherever they start
  }
  if (data.empty() && !detachedHeader)
  {
    CheckDataLength(fs::file_size(path) - std::min(fs::file_size(path), headerEnd + std::uintmax_t(skip)), need);
  }
  else if (!data.empty() && data.find_first_of("% ") == std::string::npos && data != "LIST")
  {
    const fs::path file = fs::path(path).parent_path() / data;
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    if (!ec)
    {
      CheckDataLength(size - std::min(size, std::uintmax_t(skip)), need);
    }
  }
}

/** NIfTI-1, plain or gzip (zlib reads both): spacings, qform and sform, and the data length. */
void CheckNifti(const std::string & path)
{
  std::array<unsigned char, 348> h{};
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr)
  {
    return;
  }
  const int read = gzread(file, h.data(), unsigned(h.size()));
  gzclose(file);
  if (read != int(h.size()))
  {
    throw Refused("its NIfTI header ends after " + std::to_string(std::max(read, 0)) + " of 348 bytes");
  }
  std::int32_t sizeofHeader;
  std::memcpy(&sizeofHeader, h.data(), 4);
  const bool swapped = sizeofHeader != 348;
  if (swapped && __builtin_bswap32(std::uint32_t(sizeofHeader)) != 348)
  {
    return; // NIfTI-2 (540) or not NIfTI: left to ITK
  }
  auto int16 = [&](std::size_t at)
  {
    std::uint16_t v;
    std::memcpy(&v, h.data() + at, 2);
    return std::int16_t(swapped ? __builtin_bswap16(v) : v);
  };
  auto float32 = [&](std::size_t at)
  {
    std::uint32_t v;
    std::memcpy(&v, h.data() + at, 4);
    v = swapped ? __builtin_bswap32(v) : v;
    float f;
    std::memcpy(&f, &v, 4);
    return double(f);
  };
  const int dimensions = std::clamp<int>(int16(40), 0, 7);
  for (int axis = 1; axis <= std::min(dimensions, 3); ++axis)
  {
    const double pixdim = float32(76 + 4 * std::size_t(axis));
    if (!std::isfinite(pixdim) || pixdim == 0)
    {
      std::ostringstream why;
      why << "its pixdim[" << axis << "] (the spacing of axis " << axis - 1 << ") is " << pixdim
          << "; it must be finite and non-zero";
      throw Refused(why.str());
    }
  }
  auto checkFinite = [&](std::size_t first, std::size_t count, const char * what)
  {
    for (std::size_t k = 0; k < count; ++k)
    {
      if (!std::isfinite(float32(first + 4 * k)))
      {
        throw Refused(std::string("its ") + what + " holds a non-finite value");
      }
    }
  };
  if (int16(252) > 0)
  {
    checkFinite(256, 6, "qform (quatern_b, c, d, qoffset_x, y, z)");
  }
  if (int16(254) > 0)
  {
    checkFinite(280, 12, "sform (srow_x, srow_y, srow_z)");
  }
  if (std::memcmp(h.data() + 344, "n+1", 4) != 0)
  {
    return; // a .hdr/.img pair: left to ITK
  }
  std::uintmax_t voxels = 1;
  for (int axis = 1; axis <= dimensions; ++axis)
  {
    voxels *= std::uintmax_t(std::max<int>(1, int16(40 + 2 * std::size_t(axis))));
  }
  const double offset = float32(108);
  const std::uintmax_t start = offset >= 348 ? std::uintmax_t(offset) : 352;
  const std::uintmax_t need = voxels * std::uintmax_t(std::max<int>(0, int16(72))) / 8;
  if (LowerCaseExtension(path) == ".nii")
  {
    const std::uintmax_t size = fs::file_size(path);
    CheckDataLength(size - std::min(size, start), need);
    return;
  }
  // .nii.gz: ITK 5.2 reads a cut stream without an error (a ball came out at 40 % of its volume),
  // so the stream is decompressed once here to count its bytes.
  file = gzopen(path.c_str(), "rb");
  if (file == nullptr)
  {
    return;
  }
  std::vector<char> buffer(1 << 20);
  std::uintmax_t total = 0;
  for (int n; (n = gzread(file, buffer.data(), unsigned(buffer.size()))) > 0;)
  {
    total += std::uintmax_t(n);
  }
  gzclose(file);
  CheckDataLength(total - std::min(total, start), need);
}

/** MetaImage: the length of uncompressed data, in the file (LOCAL) or in its one data file. */
void CheckMetaImage(const std::string & path)
{
  std::ifstream in(path, std::ios::binary);
  std::map<std::string, std::string> fields;
  for (std::string line; std::getline(in, line);)
  {
    const auto equals = line.find('=');
    if (equals == std::string::npos)
    {
      continue;
    }
    const std::string key = Lower(Trim(line.substr(0, equals)));
    fields[key] = Trim(line.substr(equals + 1));
    if (key == "elementdatafile")
    {
      break;
    }
  }
  if (!fields.count("elementdatafile"))
  {
    return;
  }
  std::error_code ec;
  if (Lower(fields["compresseddata"]) == "true")
  {
    // ITK 5.2 only warns ("data not read completely") and goes on: the compressed size is known.
    if (fields["elementdatafile"] == "LOCAL" && fields.count("compresseddatasize"))
    {
      const std::uintmax_t size = fs::file_size(path), start = in.good() ? std::uintmax_t(in.tellg()) : size;
      const double compressed = Number(fields["compresseddatasize"]);
      if (compressed > 0 && size - std::min(size, start) < std::uintmax_t(compressed))
      {
        throw Refused("its compressed data end after " + std::to_string(size - std::min(size, start)) + " of " +
                      std::to_string(std::uintmax_t(compressed)) + " bytes");
      }
    }
    return;
  }
  static const std::map<std::string, std::size_t> sizes{
    { "MET_UCHAR", 1 }, { "MET_CHAR", 1 },      { "MET_SHORT", 2 },      { "MET_USHORT", 2 }, { "MET_INT", 4 },
    { "MET_UINT", 4 },  { "MET_LONG_LONG", 8 }, { "MET_ULONG_LONG", 8 }, { "MET_FLOAT", 4 },  { "MET_DOUBLE", 8 }
  };
  const auto type = sizes.find(Trim(fields["elementtype"]));
  if (type == sizes.end())
  {
    return;
  }
  const double channels = fields.count("elementnumberofchannels") ? Number(fields["elementnumberofchannels"]) : 1.0;
  const std::uintmax_t need =
    ProductOf(Tokens(fields["dimsize"])) * type->second * std::uintmax_t(std::max(1.0, channels));
  const std::string data = fields["elementdatafile"];
  const double skip = fields.count("headersize") ? Number(fields["headersize"]) : 0.0;
  if (!(skip >= 0))
  {
    return; // -1: the data are the file's last bytes
  }
  if (data == "LOCAL")
  {
    const std::uintmax_t size = fs::file_size(path), start = in.good() ? std::uintmax_t(in.tellg()) : size;
    CheckDataLength(size - std::min(size, start), need);
  }
  else if (data.find_first_of("% ") == std::string::npos && data != "LIST")
  {
    const auto size = fs::file_size(fs::path(path).parent_path() / data, ec);
    if (!ec)
    {
      CheckDataLength(size - std::min(size, std::uintmax_t(skip)), need);
    }
  }
}
} // namespace

void CheckHeaderBeforeItkReadsIt(const std::string & path)
{
  const std::string extension = LowerCaseExtension(path);
  if (extension == ".nrrd" || extension == ".nhdr")
  {
    CheckNrrd(path, extension == ".nhdr");
  }
  else if (extension == ".nii" || extension == ".nii.gz")
  {
    CheckNifti(path);
  }
  else if (extension == ".mha" || extension == ".mhd")
  {
    CheckMetaImage(path);
  }
}

} // namespace dciso
