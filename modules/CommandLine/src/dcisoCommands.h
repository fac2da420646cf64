#ifndef dcisoCommands_h
#define dcisoCommands_h

#include <string>
#include <vector>

namespace dciso::cli
{
// Each returns the process exit code: 0 done, 1 the input or the work failed, 2 bad usage
// (usage errors are thrown as UsageError and mapped to 2 by main).
int RunPhantom(const std::vector<std::string> & args);
int RunInfo(const std::vector<std::string> & args);
int RunSurface(const std::vector<std::string> & args);
/** `volume` and `skeleton`: announced, not built yet; they say so and exit 1. */
int RunNotAvailableYet(const std::string & command, const std::vector<std::string> & args);

} // namespace dciso::cli

#endif
