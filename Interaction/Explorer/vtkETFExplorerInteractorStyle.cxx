#include "vtkETFExplorerInteractorStyle.h"

#include "vtkContextInteractorStyle.h"
#include "vtkContextScene.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkETFExplorerInteractorStyle);

namespace
{
// vtkContextInteractorStyle is the one public way into a scene's events
// (vtkContextScene's event methods are protected, for that style only). This
// one is given the interactor without observing it: the explorer style calls
// its handlers for the events over its scene's viewport. It renders after an
// event only when the scene changed (hovering the histogram must not re-render
// the volume).
class SceneForwarder : public vtkContextInteractorStyle
{
public:
  static SceneForwarder* New()
  {
    auto* forwarder = new SceneForwarder;
    forwarder->InitializeObjectBase();
    return forwarder;
  }
  void UseInteractor(vtkRenderWindowInteractor* interactor) { this->Interactor = interactor; }
  void OnSceneModified() override
  {
    if (this->Interactor)
    {
      this->vtkContextInteractorStyle::OnSceneModified();
    }
  }

  // Calls one of vtkContextInteractorStyle's handlers (not overridden here,
  // so the virtual call lands there). It passes an event no item took to
  // vtkInteractorStyle's handler, which for these events does nothing.
  void Handle(void (vtkContextInteractorStyle::*handler)()) { (this->*handler)(); }

protected:
  void RenderNow() override
  {
    // The explorer style decides when to render (after the handler returns).
    if (this->SceneTimerId > 0 && this->Interactor)
    {
      this->Interactor->DestroyTimer(this->SceneTimerId);
      this->SceneTimerId = 0;
    }
  }
};
} // namespace

vtkETFExplorerInteractorStyle::vtkETFExplorerInteractorStyle() = default;
vtkETFExplorerInteractorStyle::~vtkETFExplorerInteractorStyle() = default;

void vtkETFExplorerInteractorStyle::AddScene(vtkContextScene* scene, vtkRenderer* renderer)
{
  if (scene && renderer)
  {
    vtkNew<SceneForwarder> forwarder;
    forwarder->UseInteractor(this->Interactor);
    forwarder->SetScene(scene);
    this->Scenes.push_back({ scene, renderer, forwarder.Get() });
  }
}

void vtkETFExplorerInteractorStyle::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  this->Superclass::SetInteractor(interactor);
  for (SceneEntry& entry : this->Scenes)
  {
    static_cast<SceneForwarder*>(entry.Forwarder.Get())->UseInteractor(interactor);
  }
}

void vtkETFExplorerInteractorStyle::RemoveAllScenes()
{
  this->Scenes.clear();
  this->Captured = -1;
}

vtkETFExplorerInteractorStyle::SceneEntry* vtkETFExplorerInteractorStyle::SceneAtEvent()
{
  if (!this->Interactor)
  {
    return nullptr;
  }
  if (this->Captured >= 0 && this->Captured < static_cast<int>(this->Scenes.size()))
  {
    return &this->Scenes[this->Captured];
  }
  const int* p = this->Interactor->GetEventPosition();
  for (SceneEntry& entry : this->Scenes)
  {
    if (entry.Renderer->GetRenderWindow() && entry.Renderer->IsInViewport(p[0], p[1]))
    {
      return &entry;
    }
  }
  return nullptr;
}

void vtkETFExplorerInteractorStyle::Forward(
  SceneEntry& entry, void (vtkContextInteractorStyle::*handler)(), bool render)
{
  // A vtkContextActor paints in viewport pixels, origin at the viewport's
  // lower-left corner; the interactor reports window pixels.
  int size[2], origin[2];
  entry.Renderer->GetTiledSizeAndOrigin(size, size + 1, origin, origin + 1);
  vtkRenderWindowInteractor* interactor = this->Interactor;
  int position[2], last[2];
  interactor->GetEventPosition(position);
  interactor->GetLastEventPosition(last);
  interactor->SetEventPosition(position[0] - origin[0], position[1] - origin[1]);
  interactor->SetLastEventPosition(last[0] - origin[0], last[1] - origin[1]);
  auto* forwarder = static_cast<SceneForwarder*>(entry.Forwarder.Get());
  forwarder->Handle(handler);
  interactor->SetEventPosition(position);
  interactor->SetLastEventPosition(last);
  ++this->NumberOfSceneEvents;
  // Presses, drags, releases, the wheel and keys may edit the set, which the
  // 3D view and the strip show: one frame. Hovering renders only what it
  // changed in the scene.
  if ((render || entry.Scene->GetDirty()) && interactor->GetInitialized())
  {
    interactor->Render();
  }
}

void vtkETFExplorerInteractorStyle::OnMouseMove()
{
  // A camera drag that began in the 3D view stays there.
  if (this->State == VTKIS_NONE)
  {
    if (SceneEntry* entry = this->SceneAtEvent())
    {
      this->Forward(*entry, &vtkContextInteractorStyle::OnMouseMove, this->Captured >= 0);
      return;
    }
  }
  this->Superclass::OnMouseMove();
}

bool vtkETFExplorerInteractorStyle::ButtonDown(void (vtkContextInteractorStyle::*handler)())
{
  SceneEntry* entry = this->SceneAtEvent();
  if (!entry || this->State != VTKIS_NONE)
  {
    return false;
  }
  this->Captured = static_cast<int>(entry - this->Scenes.data());
  this->Forward(*entry, handler, true);
  return true;
}

bool vtkETFExplorerInteractorStyle::ButtonUp(void (vtkContextInteractorStyle::*handler)())
{
  if (this->Captured < 0)
  {
    return false;
  }
  SceneEntry& entry = this->Scenes[this->Captured];
  this->Captured = -1;
  this->Forward(entry, handler, true);
  return true;
}

void vtkETFExplorerInteractorStyle::OnLeftButtonDown()
{
  if (!this->ButtonDown(&vtkContextInteractorStyle::OnLeftButtonDown))
    this->Superclass::OnLeftButtonDown();
}
void vtkETFExplorerInteractorStyle::OnLeftButtonUp()
{
  if (!this->ButtonUp(&vtkContextInteractorStyle::OnLeftButtonUp))
    this->Superclass::OnLeftButtonUp();
}
void vtkETFExplorerInteractorStyle::OnMiddleButtonDown()
{
  if (!this->ButtonDown(&vtkContextInteractorStyle::OnMiddleButtonDown))
    this->Superclass::OnMiddleButtonDown();
}
void vtkETFExplorerInteractorStyle::OnMiddleButtonUp()
{
  if (!this->ButtonUp(&vtkContextInteractorStyle::OnMiddleButtonUp))
    this->Superclass::OnMiddleButtonUp();
}
void vtkETFExplorerInteractorStyle::OnRightButtonDown()
{
  if (!this->ButtonDown(&vtkContextInteractorStyle::OnRightButtonDown))
    this->Superclass::OnRightButtonDown();
}
void vtkETFExplorerInteractorStyle::OnRightButtonUp()
{
  if (!this->ButtonUp(&vtkContextInteractorStyle::OnRightButtonUp))
    this->Superclass::OnRightButtonUp();
}
void vtkETFExplorerInteractorStyle::OnMouseWheelForward()
{
  if (SceneEntry* entry = this->SceneAtEvent())
    this->Forward(*entry, &vtkContextInteractorStyle::OnMouseWheelForward, true);
  else
    this->Superclass::OnMouseWheelForward();
}
void vtkETFExplorerInteractorStyle::OnMouseWheelBackward()
{
  if (SceneEntry* entry = this->SceneAtEvent())
    this->Forward(*entry, &vtkContextInteractorStyle::OnMouseWheelBackward, true);
  else
    this->Superclass::OnMouseWheelBackward();
}

void vtkETFExplorerInteractorStyle::OnKeyPress()
{
  this->KeyOverScene = false;
  if (SceneEntry* entry = this->SceneAtEvent())
  {
    this->KeyOverScene = true;
    this->Forward(*entry, &vtkContextInteractorStyle::OnKeyPress, true);
    return;
  }
  this->Superclass::OnKeyPress();
}

void vtkETFExplorerInteractorStyle::OnKeyRelease()
{
  if (SceneEntry* entry = this->SceneAtEvent())
  {
    this->Forward(*entry, &vtkContextInteractorStyle::OnKeyRelease, false);
    return;
  }
  this->Superclass::OnKeyRelease();
}

void vtkETFExplorerInteractorStyle::OnChar()
{
  // Over the editor or the strip, keys are theirs: the trackball's w, s, r,
  // f, p, u, 3 must not also switch the 3D view; q and e still quit.
  const char key = this->Interactor ? this->Interactor->GetKeyCode() : 0;
  if (this->KeyOverScene && key != 'q' && key != 'Q' && key != 'e' && key != 'E')
  {
    return;
  }
  this->Superclass::OnChar();
}

void vtkETFExplorerInteractorStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scenes: " << this->Scenes.size() << "\n";
  os << indent << "NumberOfSceneEvents: " << this->NumberOfSceneEvents << "\n";
}
