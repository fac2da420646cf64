#ifndef dcisoProgress_h
#define dcisoProgress_h

#include <itkCommand.h>
#include <itkProcessObject.h>

#include <string>

namespace dciso::cli
{
/** A progress bar on stderr fed by ITK progress events; silent when stderr is not a terminal or
 * when quiet. */
class ProgressBar : public itk::Command
{
public:
  using Self = ProgressBar;
  using Pointer = itk::SmartPointer<Self>;
  itkNewMacro(Self);

  static Pointer Attach(itk::ProcessObject * process, const std::string & label, bool quiet);

  void Execute(itk::Object * caller, const itk::EventObject & event) override;
  void Execute(const itk::Object * caller, const itk::EventObject & event) override;

private:
  std::string m_Label;
  int m_LastPercent{ -1 };
};

} // namespace dciso::cli

#endif
