#include "dcisoAtomicOutput.h"

#include <algorithm>
#include <csignal>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace dciso
{
namespace
{
/** The name of this run's temporary folders for `file`: the pid lets a later run tell whether
 * their writer is still alive. */
std::string PartialPrefix(const std::string & file)
{
  return ".dciso-partial-" + file + "-";
}

/** Removes the temporary folders that earlier runs writing `file` into `parent` left behind when
 * they were killed (SIGKILL cannot be caught): those whose writer's pid is no longer alive. */
void RemoveStaleTemporaries(const fs::path & parent, const std::string & file)
{
  const std::string prefix = PartialPrefix(file);
  std::error_code ec;
  for (const auto & entry : fs::directory_iterator(parent, ec))
  {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || !entry.is_directory(ec))
    {
      continue;
    }
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    const bool writerGone = pid > 0 && kill(pid_t(pid), 0) != 0 && errno == ESRCH;
    // A pid in use again by another program keeps the folder: never a live writer's folder removed.
    if (writerGone)
    {
      fs::remove_all(entry.path(), ec);
    }
  }
}

/** The temporary folders of this process, for the signal handler: plain arrays, since a handler
 * may only call async-signal-safe functions. */
constexpr int MaximumOpenOutputs = 16;
constexpr std::size_t MaximumPathLength = 4096;
char g_OpenFolders[MaximumOpenOutputs][MaximumPathLength];
volatile std::sig_atomic_t g_FolderInUse[MaximumOpenOutputs];

int RegisterFolder(const std::string & folder)
{
  for (int k = 0; k < MaximumOpenOutputs; ++k)
  {
    if (!g_FolderInUse[k] && folder.size() < MaximumPathLength)
    {
      std::memcpy(g_OpenFolders[k], folder.c_str(), folder.size() + 1);
      g_FolderInUse[k] = 1;
      return k;
    }
  }
  return -1; // more outputs open at once than slots: that folder is left to RemoveStaleTemporaries
}

extern "C" void RemoveOpenFoldersAndReraise(int signal)
{
  for (int k = 0; k < MaximumOpenOutputs; ++k)
  {
    if (!g_FolderInUse[k])
    {
      continue;
    }
    if (DIR * dir = opendir(g_OpenFolders[k]))
    {
      char file[MaximumPathLength];
      while (const dirent * e = readdir(dir))
      {
        const std::size_t a = std::strlen(g_OpenFolders[k]), b = std::strlen(e->d_name);
        if (e->d_name[0] != '.' && a + b + 2 < MaximumPathLength)
        {
          std::memcpy(file, g_OpenFolders[k], a);
          file[a] = '/';
          std::memcpy(file + a + 1, e->d_name, b + 1);
          unlink(file);
        }
      }
      closedir(dir);
    }
    rmdir(g_OpenFolders[k]);
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}
} // namespace

void RemovePartialOutputsOnSignals()
{
  for (const int s : { SIGINT, SIGTERM, SIGHUP })
  {
    std::signal(s, RemoveOpenFoldersAndReraise);
  }
}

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
  RemoveStaleTemporaries(parent, dest.filename().string());
  std::string pattern =
    (parent / (PartialPrefix(dest.filename().string()) + std::to_string(getpid()) + "-XXXXXX")).string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr)
  {
    throw std::runtime_error("cannot write '" + destination + "': " + std::strerror(errno));
  }
  m_TemporaryFolder = buffer.data();
  m_Slot = RegisterFolder(m_TemporaryFolder);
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
  if (m_Slot >= 0)
  {
    g_FolderInUse[m_Slot] = 0;
    m_Slot = -1;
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
