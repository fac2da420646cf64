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
/** The stages after the surface: the inner tetrahedra, the pruned skeleton, the local thickness,
 * and all of them with one report. */
int RunVolume(const std::vector<std::string> & args);
int RunSkeleton(const std::vector<std::string> & args);
int RunThickness(const std::vector<std::string> & args);
int RunAll(const std::vector<std::string> & args);

} // namespace dciso::cli

#endif
