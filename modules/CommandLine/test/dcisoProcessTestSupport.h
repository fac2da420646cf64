#ifndef dcisoProcessTestSupport_h
#define dcisoProcessTestSupport_h
// Runs programs as a user would (a shell command, stdout and stderr to files), for the tests of
// the command-line tool.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace dciso::test
{
namespace fs = std::filesystem;

struct Result
{
  int exitCode{ -1 };
  std::string out;
  std::string err;
};

/** One folder per test, emptied when the test first asks for it: ctest runs each test in its own
 * process, and a plain run of the executable (as the sanitizer job does) runs them all in one. */
inline fs::path Scratch()
{
  static std::map<std::string, fs::path> folders;
  const auto * test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(test->test_suite_name()) + "." + test->name();
  for (char & c : name)
  {
    c = (c == '/') ? '_' : c;
  }
  auto [it, created] = folders.emplace(name, fs::temp_directory_path() / "dciso-cli-test" / name);
  if (created)
  {
    fs::remove_all(it->second);
    fs::create_directories(it->second);
  }
  return it->second;
}

inline std::string Slurp(const fs::path & path)
{
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/** Runs `program arguments` with no standard input; returns its exit code (128 + signal when it
 * was killed) and what it printed. */
inline Result Run(const std::string & program, const std::string & arguments)
{
  const fs::path out = Scratch() / "stdout.txt", err = Scratch() / "stderr.txt";
  const std::string command = program + " " + arguments + " > " + out.string() + " 2> " + err.string() + " < /dev/null";
  const int status = std::system(command.c_str());
  Result r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = Slurp(out);
  r.err = Slurp(err);
  return r;
}
} // namespace dciso::test

#endif
