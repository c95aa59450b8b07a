// Emits one vtkErrorMacro and exits 0. Registered with the project's failure
// regex and WILL_FAIL: if the regex stops matching what VTK prints for an
// error, this test turns red (see CMake/vtketfTesting.cmake).
#include "vtkNew.h"
#include "vtkObject.h"

#include <cstdlib>

int main()
{
  vtkNew<vtkObject> object;
  vtkErrorWithObjectMacro(object, "deliberate error: the failure regex must catch this line");
  return EXIT_SUCCESS;
}
