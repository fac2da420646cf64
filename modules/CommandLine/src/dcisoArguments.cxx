#include "dcisoArguments.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace dciso::cli
{
Arguments::Arguments(std::string command, std::vector<OptionSpec> options, std::vector<std::string> positionalNames)
  : m_Command(std::move(command))
  , m_Options(std::move(options))
  , m_PositionalNames(std::move(positionalNames))
{
}

void Arguments::Parse(const std::vector<std::string> & args)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    std::string arg = args[i];
    if (arg == "--help" || arg == "-h")
    {
      m_Help = true;
      continue;
    }
    if (arg.size() > 1 && arg[0] == '-' && !(std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.'))
    {
      std::string value;
      bool hasValue = false;
      const auto equals = arg.find('=');
      if (equals != std::string::npos)
      {
        value = arg.substr(equals + 1);
        arg = arg.substr(0, equals);
        hasValue = true;
      }
      const OptionSpec * spec = nullptr;
      for (const auto & o : m_Options)
      {
        if (o.name == arg)
        {
          spec = &o;
        }
      }
      if (spec == nullptr)
      {
        throw UsageError("unknown option '" + arg + "' for 'dciso " + m_Command + "' (see dciso " + m_Command +
                         " --help)");
      }
      if (m_Values.count(arg) > 0)
      {
        // The last one winning silently hid typing mistakes ("--level 100 ... --level 10").
        throw UsageError("option '" + arg + "' is given twice");
      }
      if (spec->argument.empty())
      {
        if (hasValue)
        {
          throw UsageError("option '" + arg + "' takes no value");
        }
        m_Values[arg] = "1";
        continue;
      }
      if (!hasValue)
      {
        if (i + 1 >= args.size())
        {
          throw UsageError("option '" + arg + "' needs a value (" + spec->argument + ")");
        }
        value = args[++i];
      }
      m_Values[arg] = value;
      continue;
    }
    m_Positionals.push_back(arg);
  }
  if (m_Help)
  {
    return;
  }
  if (m_Positionals.size() != m_PositionalNames.size())
  {
    std::ostringstream message;
    message << "'dciso " << m_Command << "' takes " << m_PositionalNames.size() << " argument"
            << (m_PositionalNames.size() == 1 ? "" : "s");
    for (const auto & n : m_PositionalNames)
    {
      message << " " << n;
    }
    message << ", got " << m_Positionals.size() << " (see dciso " << m_Command << " --help)";
    throw UsageError(message.str());
  }
}

std::string Arguments::Get(const std::string & name, const std::string & fallback) const
{
  const auto it = m_Values.find(name);
  return it == m_Values.end() ? fallback : it->second;
}

namespace
{
double ParseNumber(const std::string & option, const std::string & text)
{
  errno = 0;
  char * end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(v))
  {
    throw UsageError("option '" + option + "' expects a number, got '" + text + "'");
  }
  return v;
}
} // namespace

double Arguments::GetDouble(const std::string & name, double fallback) const
{
  return Has(name) ? ParseNumber(name, Get(name)) : fallback;
}

long long Arguments::GetInteger(const std::string & name,
                                long long fallback,
                                long long minimum,
                                long long maximum) const
{
  if (!Has(name))
  {
    return fallback;
  }
  const double v = ParseNumber(name, Get(name));
  if (v != std::floor(v) || v < double(minimum) || v > double(maximum))
  {
    throw UsageError("option '" + name + "' expects a whole number from " + std::to_string(minimum) + " to " +
                     std::to_string(maximum) + ", got '" + Get(name) + "'");
  }
  return static_cast<long long>(v);
}

std::vector<double> Arguments::GetList(const std::string & name, std::size_t count) const
{
  const std::string text = Get(name);
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    values.push_back(ParseNumber(name, item));
  }
  if (values.size() != count || (!text.empty() && text.back() == ','))
  {
    throw UsageError("option '" + name + "' expects " + std::to_string(count) + " comma-separated numbers, got '" +
                     text + "'");
  }
  return values;
}

std::array<double, 3> Arguments::GetTriple(const std::string & name, const std::array<double, 3> & fallback) const
{
  if (!Has(name))
  {
    return fallback;
  }
  const auto v = GetList(name, 3);
  return { v[0], v[1], v[2] };
}

std::array<double, 2> Arguments::GetPair(const std::string & name, const std::array<double, 2> & fallback) const
{
  if (!Has(name))
  {
    return fallback;
  }
  const auto v = GetList(name, 2);
  return { v[0], v[1] };
}

std::string Arguments::Usage(const std::string & summary) const
{
  std::ostringstream out;
  out << "usage: dciso " << m_Command;
  for (const auto & n : m_PositionalNames)
  {
    out << " " << n;
  }
  out << " [options]\n\n" << summary << "\n\noptions:\n";
  for (const auto & o : m_Options)
  {
    std::string left = "  " + o.name + (o.argument.empty() ? "" : " " + o.argument);
    out << left << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << o.help << "\n";
  }
  out << "  --help                    show this help\n";
  return out.str();
}

} // namespace dciso::cli
