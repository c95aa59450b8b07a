// Test helper of the histogram editor: the Engine CT fitted by
// vtkGMMHistogramFilter, a copy of its ETF set in a vtkETFHistogramEditorItem
// inside an 800 x 600 vtkContextView, and mouse / wheel / key events sent
// through the view's render window interactor (so they pass through
// vtkContextInteractorStyle and the scene's hit-testing as a user's would).
#ifndef etfEditorTestScene_h
#define etfEditorTestScene_h

#include "vtkAutoInit.h"
#include "vtkCommand.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkETFHistogramEditorItem.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include "etfTestArguments.h" // etf_test::Argument, used by the editor tests

#include <cmath>
#include <string>

// The Context2D OpenGL device (the tests' common autoinit list does not have it).
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);

namespace etf_test
{
/// Counts the item's interaction and selection events.
class EventCounter : public vtkCommand
{
public:
  static EventCounter* New() { return new EventCounter; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    if (event == vtkCommand::StartInteractionEvent)
    {
      ++this->Starts;
    }
    else if (event == vtkCommand::InteractionEvent)
    {
      ++this->Interactions;
    }
    else if (event == vtkCommand::EndInteractionEvent)
    {
      ++this->Ends;
    }
    else if (event == vtkCommand::SelectionChangedEvent)
    {
      ++this->Selections;
      this->LastSelection = data ? *static_cast<int*>(data) : -2;
    }
  }
  void Observe(vtkObject* item)
  {
    for (unsigned long e : { vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
           vtkCommand::EndInteractionEvent, vtkCommand::SelectionChangedEvent })
    {
      item->AddObserver(e, this);
    }
  }
  void Reset() { this->Starts = this->Interactions = this->Ends = this->Selections = 0; }
  int Starts = 0, Interactions = 0, Ends = 0, Selections = 0, LastSelection = -2;
};

struct EditorScene
{
  vtkNew<vtkNrrdReader> Reader;
  vtkNew<vtkGMMHistogramFilter> Fit;
  vtkNew<vtkEllipsoidalGaussianTransferFunction> Set;
  vtkNew<vtkETFHistogramEditorItem> Item;
  vtkNew<vtkContextView> View;
  vtkRenderWindowInteractor* Interactor = nullptr;

  explicit EditorScene(const std::string& dataDir, int width = 800, int height = 600)
  {
    this->Reader->SetFileName((dataDir + "/engine_ct.nhdr").c_str());
    this->Fit->SetInputConnection(this->Reader->GetOutputPort());
    this->Fit->Update();
    this->Set->DeepCopy(this->Fit->GetTransferFunction());
    this->Item->SetTransferFunction(this->Set);
    this->Item->SetHistogram(vtkImageData::SafeDownCast(
      this->Fit->GetOutputDataObject(vtkGMMHistogramFilter::OUTPUT_HISTOGRAM)));
    this->Item->SetMixtureFilter(this->Fit);
    this->View->GetScene()->AddItem(this->Item);
    this->View->GetRenderWindow()->SetSize(width, height);
    this->View->GetRenderWindow()->SetMultiSamples(0);
    this->Interactor = this->View->GetInteractor();
    this->Interactor->Initialize();
    this->View->Render();
  }

  /// Scene pixel (rounded) of a feature point.
  void ToPixel(const double feature[2], int pixel[2])
  {
    double scene[2];
    this->Item->FeatureToScene(feature, scene);
    pixel[0] = static_cast<int>(std::lround(scene[0]));
    pixel[1] = static_cast<int>(std::lround(scene[1]));
  }

  void Mouse(unsigned long event, int x, int y, bool ctrl = false, bool shift = false)
  {
    this->Interactor->SetEventInformation(x, y, ctrl ? 1 : 0, shift ? 1 : 0);
    this->Interactor->InvokeEvent(event);
  }

  /// Press at from, `moves` move events along the straight line, release at to.
  void Drag(const int from[2], const int to[2], int moves, bool shift = false,
    unsigned long press = vtkCommand::LeftButtonPressEvent,
    unsigned long release = vtkCommand::LeftButtonReleaseEvent)
  {
    this->Mouse(press, from[0], from[1], false, shift);
    for (int i = 1; i <= moves; ++i)
    {
      const int x = from[0] + static_cast<int>(std::lround((to[0] - from[0]) * double(i) / moves));
      const int y = from[1] + static_cast<int>(std::lround((to[1] - from[1]) * double(i) / moves));
      this->Mouse(vtkCommand::MouseMoveEvent, x, y, false, shift);
    }
    this->Mouse(release, to[0], to[1], false, shift);
  }

  /// A key press with the mouse at (x, y) (the scene gives keys to the item under the mouse).
  void Key(const char* keysym, char code, bool ctrl = false, bool shift = false, int x = 400, int y = 300)
  {
    this->Interactor->SetEventPosition(x, y);
    this->Interactor->SetKeyEventInformation(ctrl ? 1 : 0, shift ? 1 : 0, code, 1, keysym);
    this->Interactor->InvokeEvent(vtkCommand::KeyPressEvent);
  }
};
} // namespace etf_test

#endif
