#include "dcisoProgress.h"

#include <cstdio>
#include <unistd.h>

namespace dciso::cli
{
ProgressBar::Pointer ProgressBar::Attach(itk::ProcessObject * process, const std::string & label, bool quiet)
{
  if (quiet || !isatty(STDERR_FILENO))
  {
    return nullptr;
  }
  Pointer bar = New();
  bar->m_Label = label;
  process->AddObserver(itk::ProgressEvent(), bar);
  process->AddObserver(itk::EndEvent(), bar);
  return bar;
}

void ProgressBar::Execute(itk::Object * caller, const itk::EventObject & event)
{
  Execute(static_cast<const itk::Object *>(caller), event);
}

void ProgressBar::Execute(const itk::Object * caller, const itk::EventObject & event)
{
  const auto * process = dynamic_cast<const itk::ProcessObject *>(caller);
  if (process == nullptr)
  {
    return;
  }
  if (itk::EndEvent().CheckEvent(&event))
  {
    std::fprintf(stderr, "\r%-20s [%s] 100%%\n", m_Label.c_str(), std::string(40, '#').c_str());
    m_LastPercent = -1;
    return;
  }
  const int percent = static_cast<int>(100.0f * process->GetProgress());
  if (percent == m_LastPercent)
  {
    return;
  }
  m_LastPercent = percent;
  const int filled = percent * 40 / 100;
  std::fprintf(stderr,
               "\r%-20s [%s%s] %3d%%",
               m_Label.c_str(),
               std::string(filled, '#').c_str(),
               std::string(40 - filled, '.').c_str(),
               percent);
  std::fflush(stderr);
}

} // namespace dciso::cli
