#ifndef dcisoArguments_h
#define dcisoArguments_h

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dciso::cli
{
/** A mistake in the command line: exit code 2. */
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec
{
  std::string name;     // "--level" or "-o"
  std::string argument; // "" for a flag, else a placeholder such as "C"
  std::string help;
};

/** Parses `--name value`, `--name=value`, flags and positionals against a list of options. */
class Arguments
{
public:
  Arguments(std::string command, std::vector<OptionSpec> options, std::vector<std::string> positionalNames);

  /** Throws UsageError naming the bad argument. */
  void Parse(const std::vector<std::string> & args);

  bool Has(const std::string & name) const { return m_Values.count(name) > 0; }
  bool HelpRequested() const { return m_Help; }
  std::string Get(const std::string & name, const std::string & fallback = "") const;
  const std::vector<std::string> & Positionals() const { return m_Positionals; }

  double GetDouble(const std::string & name, double fallback) const;
  long long GetInteger(const std::string & name, long long fallback, long long minimum, long long maximum) const;
  /** "a,b,c" with exactly three numbers. */
  std::array<double, 3> GetTriple(const std::string & name, const std::array<double, 3> & fallback) const;
  std::array<double, 2> GetPair(const std::string & name, const std::array<double, 2> & fallback) const;
  std::vector<double> GetList(const std::string & name, std::size_t count) const;

  std::string Usage(const std::string & summary) const;

private:
  std::string m_Command;
  std::vector<OptionSpec> m_Options;
  std::vector<std::string> m_PositionalNames;
  std::map<std::string, std::string> m_Values;
  std::vector<std::string> m_Positionals;
  bool m_Help{ false };
};

} // namespace dciso::cli

#endif
