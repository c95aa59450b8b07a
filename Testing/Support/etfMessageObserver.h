// Test helper: catches vtkErrorMacro / vtkWarningMacro output of one object so
// that an expected message neither reaches the log (where the tests' failure
// regex would fail the test) nor goes unchecked.
//
//   vtkNew<etf_test::MessageObserver> messages;
//   messages->Observe(mapper);
//   ... ; ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("16"));
#ifndef etfMessageObserver_h
#define etfMessageObserver_h

#include "vtkCommand.h"
#include "vtkObject.h"

#include <string>

namespace etf_test
{
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  vtkTypeMacro(MessageObserver, vtkCommand);

  /** Catch the errors and warnings of object (call once per object). */
  void Observe(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }

  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings)++;
    this->Last = callData ? static_cast<const char*>(callData) : "";
  }

  int GetErrors() const { return this->Errors; }
  int GetWarnings() const { return this->Warnings; }
  const std::string& GetLast() const { return this->Last; }
  bool LastContains(const char* text) const { return this->Last.find(text) != std::string::npos; }
  void Reset()
  {
    this->Errors = this->Warnings = 0;
    this->Last.clear();
  }

private:
  int Errors = 0;
  int Warnings = 0;
  std::string Last;
};
} // namespace etf_test

#endif
