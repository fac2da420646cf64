#ifndef dcisoAtomicOutput_h
#define dcisoAtomicOutput_h

#include <string>

namespace dciso
{
/** \brief Writes one output atomically: a failed or interrupted run leaves no partial file.
 *
 * The writer writes to TemporaryPath(), a file of the same name inside a private folder next to
 * the destination (so that multi-file formats such as .mhd + .raw keep their relative names).
 * Commit() renames every file of that folder into the destination folder; without Commit() the
 * destructor deletes them. Renames within one file system are atomic.
 *
 * The folder is named `.dciso-partial-NAME-PID-XXXXXX`. A run killed outright (SIGKILL) leaves it
 * behind; the next AtomicOutput for the same NAME removes such folders once their PID is gone.
 * After RemovePartialOutputsOnSignals(), SIGINT, SIGTERM and SIGHUP remove them at once. */
class AtomicOutput
{
public:
  explicit AtomicOutput(const std::string & destination);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput &) = delete;
  AtomicOutput & operator=(const AtomicOutput &) = delete;

  const std::string & TemporaryPath() const { return m_TemporaryPath; }
  const std::string & Destination() const { return m_Destination; }
  /** Moves the written file(s) into place; throws std::runtime_error if nothing was written. */
  void Commit();

private:
  void RemoveTemporaryFolder() noexcept;

  std::string m_Destination;
  std::string m_TemporaryFolder;
  std::string m_TemporaryPath;
  bool m_Committed{ false };
  int m_Slot{ -1 }; // in the signal handler's list of open folders
};

/** Installs handlers for SIGINT, SIGTERM and SIGHUP that delete the temporary folders of the
 * outputs being written, then end the process by the same signal. For programs (the dciso command
 * line); a library leaves its host's signals alone. */
void RemovePartialOutputsOnSignals();

/** Writes a small text file (JSON sidecar, report) atomically. */
void WriteTextFileAtomically(const std::string & destination, const std::string & contents);

/** The file name's extension in lower case, with double extensions kept: ".nii.gz", ".vtp". */
std::string LowerCaseExtension(const std::string & path);

/** The path without its extension (as LowerCaseExtension sees it). */
std::string StripExtension(const std::string & path);

} // namespace dciso

#endif
