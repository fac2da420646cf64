#include "dcisoMeshFormats.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace dciso::formats
{
namespace
{
/** Every digit a double needs to read back as the same double. */
constexpr int FullPrecision = 17;

std::runtime_error WriteError(const std::string & path)
{
  return std::runtime_error("cannot write mesh '" + path + "': the file could not be written");
}

std::runtime_error ReadError(const std::string & path, const std::string & why)
{
  return std::runtime_error("cannot read mesh '" + path + "': " + why);
}

/** Calls f(ids) for each polygon of the mesh. */
template<typename F>
void ForEachPolygon(vtkPolyData * poly, F && f)
{
  auto ids = vtkSmartPointer<vtkIdList>::New();
  vtkCellArray * polys = poly->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(ids))
  {
    f(ids.GetPointer());
  }
}

vtkSmartPointer<vtkPolyData> MakePolyData(vtkPoints * points, vtkCellArray * polys)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

vtkSmartPointer<vtkPoints> NewDoublePoints()
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  return points;
}
} // namespace

void WriteOff(vtkPolyData * poly, const std::string & path)
{
  std::ofstream out(path);
  out << std::setprecision(FullPrecision) << "OFF\n"
      << poly->GetNumberOfPoints() << " " << poly->GetNumberOfPolys() << " 0\n";
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    out << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  ForEachPolygon(poly,
                 [&](vtkIdList * ids)
                 {
                   out << ids->GetNumberOfIds();
                   for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
                   {
                     out << " " << ids->GetId(k);
                   }
                   out << "\n";
                 });
  out.close();
  if (!out)
  {
    throw WriteError(path);
  }
}

vtkSmartPointer<vtkPolyData> ReadOff(const std::string & path)
{
  std::ifstream in(path);
  std::string header;
  in >> header;
  if (header != "OFF")
  {
    throw ReadError(path, "not an OFF file");
  }
  long long nv = 0, nf = 0, ne = 0;
  in >> nv >> nf >> ne;
  if (!in || nv < 0 || nf < 0)
  {
    throw ReadError(path, "bad OFF header");
  }
  auto points = NewDoublePoints();
  for (long long i = 0; i < nv; ++i)
  {
    double p[3];
    in >> p[0] >> p[1] >> p[2];
    points->InsertNextPoint(p);
  }
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  for (long long f = 0; f < nf; ++f)
  {
    int n = 0;
    in >> n;
    std::vector<vtkIdType> ids(std::max(n, 0));
    for (auto & id : ids)
    {
      in >> id;
      if (id < 0 || id >= nv)
      {
        throw ReadError(path, "a face refers to a missing vertex");
      }
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  if (!in)
  {
    throw ReadError(path, "truncated OFF file");
  }
  return MakePolyData(points, polys);
}

void WriteObj(vtkPolyData * poly, const std::string & path)
{
  std::ofstream out(path);
  out << std::setprecision(FullPrecision) << "# dciso surface: " << poly->GetNumberOfPoints() << " vertices, "
      << poly->GetNumberOfPolys() << " faces, coordinates at full double precision\n";
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  ForEachPolygon(poly,
                 [&](vtkIdList * ids)
                 {
                   out << "f";
                   for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
                   {
                     out << " " << ids->GetId(k) + 1;
                   }
                   out << "\n";
                 });
  out.close();
  if (!out)
  {
    throw WriteError(path);
  }
}

vtkSmartPointer<vtkPolyData> ReadObj(const std::string & path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw ReadError(path, "the file cannot be opened");
  }
  auto points = NewDoublePoints();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  std::string line;
  std::vector<vtkIdType> ids;
  while (std::getline(in, line))
  {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v")
    {
      double p[3];
      if (!(words >> p[0] >> p[1] >> p[2]))
      {
        throw ReadError(path, "a vertex line without three numbers: '" + line + "'");
      }
      points->InsertNextPoint(p);
    }
    else if (tag == "f")
    {
      ids.clear();
      std::string entry;
      while (words >> entry)
      {
        const long long id = std::stoll(entry.substr(0, entry.find('/')));
        const long long n = points->GetNumberOfPoints();
        const long long resolved = id < 0 ? n + id : id - 1;
        if (id == 0 || resolved < 0 || resolved >= n)
        {
          throw ReadError(path, "a face refers to a missing vertex: '" + line + "'");
        }
        ids.push_back(static_cast<vtkIdType>(resolved));
      }
      polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
  }
  return MakePolyData(points, polys);
}

namespace
{
/** The scalar types of PLY, with their sizes. */
enum class PlyType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

PlyType ParsePlyType(const std::string & name, const std::string & path)
{
  static const std::vector<std::pair<std::vector<std::string>, PlyType>> names{
    { { "char", "int8" }, PlyType::Int8 },        { { "uchar", "uint8" }, PlyType::UInt8 },
    { { "short", "int16" }, PlyType::Int16 },     { { "ushort", "uint16" }, PlyType::UInt16 },
    { { "int", "int32" }, PlyType::Int32 },       { { "uint", "uint32" }, PlyType::UInt32 },
    { { "float", "float32" }, PlyType::Float32 }, { { "double", "float64" }, PlyType::Float64 }
  };
  for (const auto & [spellings, type] : names)
  {
    if (std::find(spellings.begin(), spellings.end(), name) != spellings.end())
    {
      return type;
    }
  }
  throw ReadError(path, "unknown PLY property type '" + name + "'");
}

int SizeOf(PlyType type)
{
  switch (type)
  {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

struct PlyProperty
{
  std::string name;
  PlyType type{ PlyType::Float64 };
  bool list{ false };
  PlyType countType{ PlyType::UInt8 };
};

struct PlyElement
{
  std::string name;
  long long count{ 0 };
  std::vector<PlyProperty> properties;
};

/** Reads PLY scalars from the body in the file's encoding. */
class PlyBody
{
public:
  PlyBody(std::istream & in, const std::string & format, const std::string & path)
    : m_In(in)
    , m_Path(path)
    , m_Ascii(format == "ascii")
  {
    const bool little = format == "binary_little_endian";
    if (!m_Ascii && !little && format != "binary_big_endian")
    {
      throw ReadError(path, "unknown PLY format '" + format + "'");
    }
    const std::uint16_t probe = 1;
    std::uint8_t first;
    std::memcpy(&first, &probe, 1);
    m_Swap = !m_Ascii && little != (first == 1);
  }

  double Read(PlyType type)
  {
    if (m_Ascii)
    {
      double value;
      if (!(m_In >> value))
      {
        throw ReadError(m_Path, "the PLY data end early");
      }
      return value;
    }
    unsigned char bytes[8];
    const int n = SizeOf(type);
    if (!m_In.read(reinterpret_cast<char *>(bytes), n))
    {
      throw ReadError(m_Path, "the PLY data end early");
    }
    if (m_Swap)
    {
      std::reverse(bytes, bytes + n);
    }
    return Decode(bytes, type);
  }

private:
  static double Decode(const unsigned char * bytes, PlyType type)
  {
    auto as = [bytes](auto value)
    {
      std::memcpy(&value, bytes, sizeof value);
      return static_cast<double>(value);
    };
    switch (type)
    {
      case PlyType::Int8:
        return as(std::int8_t{});
      case PlyType::UInt8:
        return as(std::uint8_t{});
      case PlyType::Int16:
        return as(std::int16_t{});
      case PlyType::UInt16:
        return as(std::uint16_t{});
      case PlyType::Int32:
        return as(std::int32_t{});
      case PlyType::UInt32:
        return as(std::uint32_t{});
      case PlyType::Float32:
        return as(float{});
      case PlyType::Float64:
        return as(double{});
    }
    return 0.0;
  }

  std::istream & m_In;
  const std::string & m_Path;
  bool m_Ascii;
  bool m_Swap{ false };
};

std::vector<PlyElement> ReadPlyHeader(std::istream & in, const std::string & path, std::string & format)
{
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply")
  {
    throw ReadError(path, "not a PLY file");
  }
  std::vector<PlyElement> elements;
  while (std::getline(in, line))
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "end_header")
    {
      return elements;
    }
    if (key == "format")
    {
      words >> format;
    }
    else if (key == "element")
    {
      elements.emplace_back();
      words >> elements.back().name >> elements.back().count;
    }
    else if (key == "property")
    {
      if (elements.empty())
      {
        throw ReadError(path, "a PLY property before any element");
      }
      PlyProperty property;
      std::string type;
      words >> type;
      if (type == "list")
      {
        std::string countType, itemType;
        words >> countType >> itemType;
        property.list = true;
        property.countType = ParsePlyType(countType, path);
        property.type = ParsePlyType(itemType, path);
      }
      else
      {
        property.type = ParsePlyType(type, path);
      }
      words >> property.name;
      elements.back().properties.push_back(property);
    }
  }
  throw ReadError(path, "the PLY header has no end_header");
}
} // namespace

void WritePly(vtkPolyData * poly, const std::string & path)
{
  std::ofstream out(path, std::ios::binary);
  vtkDataArray * data = poly->GetPointData()->GetNumberOfArrays() > 0 ? poly->GetPointData()->GetArray(0) : nullptr;
  const std::string dataName = data && data->GetName() ? data->GetName() : "value";
  out << "ply\nformat binary_little_endian 1.0\ncomment dciso surface, coordinates in double\n"
      << "element vertex " << poly->GetNumberOfPoints() << "\n"
      << "property double x\nproperty double y\nproperty double z\n";
  if (data)
  {
    out << "property double " << dataName << "\n";
  }
  out << "element face " << poly->GetNumberOfPolys() << "\nproperty list uchar int vertex_indices\nend_header\n";
  // Binary little-endian: written as the machine holds them (x86 and ARM Linux are little-endian).
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
  {
    double p[4];
    poly->GetPoint(i, p);
    p[3] = data ? data->GetComponent(i, 0) : 0.0;
    out.write(reinterpret_cast<const char *>(p), static_cast<std::streamsize>((data ? 4 : 3) * sizeof(double)));
  }
  bool tooLarge = false;
  ForEachPolygon(poly,
                 [&](vtkIdList * ids)
                 {
                   const vtkIdType n = ids->GetNumberOfIds();
                   tooLarge = tooLarge || n > 255;
                   const auto count = static_cast<std::uint8_t>(n);
                   out.write(reinterpret_cast<const char *>(&count), 1);
                   for (vtkIdType k = 0; k < n; ++k)
                   {
                     const auto id = static_cast<std::int32_t>(ids->GetId(k));
                     out.write(reinterpret_cast<const char *>(&id), sizeof id);
                   }
                 });
  if (tooLarge || poly->GetNumberOfPoints() > INT32_MAX)
  {
    throw std::runtime_error("cannot write mesh '" + path + "': too large for PLY's uchar/int faces");
  }
  out.close();
  if (!out)
  {
    throw WriteError(path);
  }
}

vtkSmartPointer<vtkPolyData> ReadPly(const std::string & path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw ReadError(path, "the file cannot be opened");
  }
  std::string format;
  const std::vector<PlyElement> elements = ReadPlyHeader(in, path, format);
  PlyBody body(in, format, path);
  auto points = NewDoublePoints();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> ids;
  long long vertices = 0;
  for (const PlyElement & element : elements)
  {
    const bool isVertex = element.name == "vertex", isFace = element.name == "face";
    for (long long e = 0; e < element.count; ++e)
    {
      double p[3] = { 0, 0, 0 };
      for (const PlyProperty & property : element.properties)
      {
        if (property.list)
        {
          const auto n = static_cast<long long>(body.Read(property.countType));
          const bool indices = isFace && (property.name == "vertex_indices" || property.name == "vertex_index");
          ids.clear();
          for (long long k = 0; k < n; ++k)
          {
            const auto id = static_cast<long long>(body.Read(property.type));
            if (indices && (id < 0 || id >= vertices))
            {
              throw ReadError(path, "a face refers to a missing vertex");
            }
            ids.push_back(static_cast<vtkIdType>(id));
          }
          if (indices)
          {
            polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
          }
          continue;
        }
        const double value = body.Read(property.type);
        if (isVertex && property.name.size() == 1 && property.name[0] >= 'x' && property.name[0] <= 'z')
        {
          p[property.name[0] - 'x'] = value;
        }
      }
      if (isVertex)
      {
        points->InsertNextPoint(p);
      }
    }
    if (isVertex)
    {
      vertices = element.count;
    }
  }
  return MakePolyData(points, polys);
}
} // namespace dciso::formats
