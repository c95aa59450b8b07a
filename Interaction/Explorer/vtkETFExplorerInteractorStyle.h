/**
 * @class   vtkETFExplorerInteractorStyle
 * @brief   one interactor for a window of several viewports: Context2D scenes
 *          (the histogram editor, the preview strip) get the events over their
 *          viewport, the 3D view gets trackball camera interaction
 *
 * vtkContextInteractorStyle drives one scene that fills its window; in the
 * explorer the scenes sit in viewports of the window the 3D view shares.
 * This style sends each mouse event to the scene whose renderer's viewport
 * is under the mouse (positions made relative to that viewport, which is
 * where a vtkContextActor paints), keeps sending a drag to the scene it began
 * in until the button is released, and gives everything else to
 * vtkInteractorStyleTrackballCamera. Key presses go to the scene under the
 * mouse (the trackball's own keys then do nothing, but q and e still quit);
 * over the 3D view the trackball style's keys apply. A press, a drag move, a
 * release, the wheel or a key over a scene renders one frame (it may have
 * edited the set the 3D view shows); hovering renders only when it changed
 * the scene.
 */
#ifndef vtkETFExplorerInteractorStyle_h
#define vtkETFExplorerInteractorStyle_h

#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkSmartPointer.h"                 // For vtkSmartPointer
#include "vtketfInteractionExplorerModule.h" // For export macro

#include <vector> // For std::vector

class vtkContextInteractorStyle;
class vtkContextScene;
class vtkRenderer;

class VTKETFINTERACTIONEXPLORER_EXPORT vtkETFExplorerInteractorStyle
  : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkETFExplorerInteractorStyle* New();
  vtkTypeMacro(vtkETFExplorerInteractorStyle, vtkInteractorStyleTrackballCamera);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** A scene drawn (by a vtkContextActor) in renderer's viewport. */
  void AddScene(vtkContextScene* scene, vtkRenderer* renderer);
  /** The interactor, handed to the scenes' event forwarders too. */
  void SetInteractor(vtkRenderWindowInteractor* interactor) override;
  /** Forget every scene. */
  void RemoveAllScenes();
  /** Events given to scenes since construction (for tests). */
  vtkGetMacro(NumberOfSceneEvents, int);

  void OnMouseMove() override;
  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMiddleButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnKeyPress() override;
  void OnKeyRelease() override;
  void OnChar() override;

protected:
  vtkETFExplorerInteractorStyle();
  ~vtkETFExplorerInteractorStyle() override;

  int NumberOfSceneEvents = 0;

private:
  vtkETFExplorerInteractorStyle(const vtkETFExplorerInteractorStyle&) = delete;
  void operator=(const vtkETFExplorerInteractorStyle&) = delete;

  struct SceneEntry
  {
    vtkSmartPointer<vtkContextScene> Scene;
    vtkSmartPointer<vtkRenderer> Renderer;
    vtkSmartPointer<vtkContextInteractorStyle> Forwarder; // hands events to Scene
  };
  // The scene under the event position (or the one holding a drag), or nullptr.
  SceneEntry* SceneAtEvent();
  // Calls handler on entry's forwarder with the event position made
  // relative to entry's viewport, then renders when render is true or the
  // scene became dirty.
  void Forward(SceneEntry& entry, void (vtkContextInteractorStyle::*handler)(), bool render);
  bool ButtonDown(void (vtkContextInteractorStyle::*handler)());
  bool ButtonUp(void (vtkContextInteractorStyle::*handler)());

  std::vector<SceneEntry> Scenes;
  int Captured = -1;      // index of the scene that holds a drag
  bool KeyOverScene = false; // the last key press went to a scene
};

#endif
