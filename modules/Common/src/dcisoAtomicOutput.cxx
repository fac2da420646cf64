#include "dcisoAtomicOutput.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace dciso
{
AtomicOutput::AtomicOutput(const std::string & destination)
  : m_Destination(destination)
{
  if (destination.empty())
  {
    throw std::runtime_error("empty output file name");
  }
  const fs::path dest(destination);
  if (dest.filename().empty())
  {
    throw std::runtime_error("output '" + destination + "' names a folder, not a file");
  }
  fs::path parent = dest.parent_path();
  if (parent.empty())
  {
    parent = ".";
  }
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
  {
    throw std::runtime_error("cannot write '" + destination + "': folder '" + parent.string() + "' does not exist");
  }
  if (fs::is_directory(dest, ec))
  {
    throw std::runtime_error("cannot write '" + destination + "': it is a folder");
  }
  std::string pattern = (parent / (".dciso-partial-" + dest.filename().string() + "-XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr)
  {
    throw std::runtime_error("cannot write '" + destination + "': " + std::strerror(errno));
  }
  m_TemporaryFolder = buffer.data();
  m_TemporaryPath = (fs::path(m_TemporaryFolder) / dest.filename()).string();
}

AtomicOutput::~AtomicOutput()
{
  RemoveTemporaryFolder();
}

void AtomicOutput::Commit()
{
  if (m_Committed)
  {
    return;
  }
  std::error_code ec;
  if (!fs::exists(m_TemporaryPath, ec))
  {
    throw std::runtime_error("writing '" + m_Destination + "' produced no file");
  }
  const fs::path parent =
    fs::path(m_Destination).parent_path().empty() ? fs::path(".") : fs::path(m_Destination).parent_path();
  // Companion files first (e.g. .raw of a .mhd), the named file last.
  std::vector<fs::path> files;
  for (const auto & entry : fs::directory_iterator(m_TemporaryFolder))
  {
    if (entry.path() != fs::path(m_TemporaryPath))
    {
      files.push_back(entry.path());
    }
  }
  files.push_back(m_TemporaryPath);
  for (const auto & file : files)
  {
    fs::rename(file, parent / file.filename(), ec);
    if (ec)
    {
      throw std::runtime_error("cannot move '" + file.string() + "' into place: " + ec.message());
    }
  }
  m_Committed = true;
  RemoveTemporaryFolder();
}

void AtomicOutput::RemoveTemporaryFolder() noexcept
{
  if (!m_TemporaryFolder.empty())
  {
    std::error_code ec;
    fs::remove_all(m_TemporaryFolder, ec);
    m_TemporaryFolder.clear();
  }
}

void WriteTextFileAtomically(const std::string & destination, const std::string & contents)
{
  AtomicOutput output(destination);
  {
    std::ofstream stream(output.TemporaryPath(), std::ios::binary);
    stream << contents;
    stream.close();
    if (!stream)
    {
      throw std::runtime_error("cannot write '" + destination + "'");
    }
  }
  output.Commit();
}

std::string LowerCaseExtension(const std::string & path)
{
  std::string name = fs::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char * doubleExtension : { ".nii.gz", ".vtk.gz" })
  {
    const std::string ext(doubleExtension);
    if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0)
    {
      return ext;
    }
  }
  const auto dot = name.rfind('.');
  return (dot == std::string::npos || dot == 0) ? std::string() : name.substr(dot);
}

std::string StripExtension(const std::string & path)
{
  return path.substr(0, path.size() - LowerCaseExtension(path).size());
}

} // namespace dciso
