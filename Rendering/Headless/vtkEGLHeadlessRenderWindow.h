/**
 * @class   vtkEGLHeadlessRenderWindow
 * @brief   Render window that renders without any X server, through EGL.
 *
 * Debian's VTK 9.1 is built for X11/GLX only: without a display,
 * SetOffScreenRendering(1) aborts with "bad X server connection". This window
 * creates its own EGL display and OpenGL (3.2 core or later) context and lets
 * vtkGenericOpenGLRenderWindow drive it. VTK renders into its own framebuffer
 * objects, so no window-system surface is needed; pixels are read back with
 * GetRGBAPixelData, GetPixelData or vtkWindowToImageFilter.
 *
 * The display is chosen, in order, from: the EGL device given by DeviceIndex
 * (if >= 0), else the first hardware EGL device (NVIDIA, or a DRM render node
 * through Mesa), Mesa's surfaceless platform (llvmpipe on a CPU-only server),
 * EGL_DEFAULT_DISPLAY, and last any (software) EGL device. The context is made
 * current surfaceless when EGL_KHR_surfaceless_context is offered, otherwise
 * with a 1x1 pbuffer.
 *
 * The module (vtketf::ETFRenderingHeadless) is built only where it is needed
 * and possible: VTK older than 9.4 (9.4 selects EGL at run time itself and
 * replaced GLEW by glad) and libEGL found at configure time. When EGL cannot
 * be used at run time (no EGL vendor, device or display, no OpenGL 3.2
 * context) Render() reports it once with vtkErrorMacro and draws nothing.
 * IsEGLUsable() probes the same path without reporting errors.
 *
 * Not supported: interactors that need a window system (the default
 * vtkRenderWindowInteractor on Linux is the X one, which crashes without an
 * X server); drive the camera in code or use vtkGenericRenderWindowInteractor
 * (what MakeRenderWindowInteractor returns). Stereo and cursors are no-ops.
 */

#ifndef vtkEGLHeadlessRenderWindow_h
#define vtkEGLHeadlessRenderWindow_h

#include "vtketfRenderingHeadlessModule.h" // For export macro
#include "vtkGenericOpenGLRenderWindow.h"

#include <string> // For the status message

class VTKETFRENDERINGHEADLESS_EXPORT vtkEGLHeadlessRenderWindow : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkEGLHeadlessRenderWindow* New();
  vtkTypeMacro(vtkEGLHeadlessRenderWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * EGL device to render on (index into eglQueryDevicesEXT), or -1 to choose
   * automatically (see the class description). Takes effect when the context
   * is created. Initial value: -1.
   */
  vtkSetClampMacro(DeviceIndex, int, -1, VTK_INT_MAX);
  vtkGetMacro(DeviceIndex, int);
  ///@}

  /**
   * Creates the EGL display and context if not done yet and makes it current.
   * Returns false (after a vtkErrorMacro) when EGL cannot be used.
   */
  bool CreateEGLContext();

  /**
   * True when a context could be created on this machine. Probes with a
   * temporary display and context, reports no errors.
   */
  static bool IsEGLUsable();

  /**
   * What was used ("device 0 (EGL_NV_device_cuda)", "Mesa surfaceless", ...)
   * or, when no context could be created, why not. Empty before the first try.
   */
  const char* GetEGLStatus() { return this->EGLStatus.c_str(); }

  /**
   * True while this window holds an EGL context.
   */
  bool HasEGLContext() { return this->Context != nullptr; }

  ///@{
  /**
   * The OpenGL context is this window's own EGL context.
   */
  void Initialize() override;
  void Render() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override;
  vtkTypeBool IsDirect() override;
  void Finalize() override;
  ///@}

  ///@{
  /**
   * The EGL display, context and surface (EGLDisplay, EGLContext, EGLSurface;
   * the surface is null when the context is current surfaceless), null
   * before creation. GetGenericContext() is the context too; the generic
   * display id stays null, since X code would take it for an X Display.
   */
  void* GetEGLDisplay() { return this->Display; }
  void* GetEGLContext() { return this->Context; }
  void* GetEGLSurface() { return this->Surface; }
  void* GetGenericContext() override { return this->Context; }
  ///@}

  /**
   * A vtkGenericRenderWindowInteractor: the default (X) interactor crashes
   * without an X server. It has no event loop; feed it events in code and
   * give it a style that needs no timers (e.g. trackball camera).
   */
  vtkRenderWindowInteractor* MakeRenderWindowInteractor() override;

  /**
   * Reads VTK's framebuffers; an error, not a crash, before the first Render().
   */
  int ReadPixels(
    const vtkRecti& rect, int front, int glFormat, int glType, void* data, int right = 0) override;

protected:
  vtkEGLHeadlessRenderWindow();
  ~vtkEGLHeadlessRenderWindow() override;

  /**
   * Loads the OpenGL entry points with GLEW. Debian's GLEW is GLX-only: its
   * glewInit() loads the core entry points, then fails with NO_GLX_DISPLAY;
   * that failure is harmless here and must not be reported on every render.
   */
  void OpenGLInitContext() override;

  void DestroyEGLContext();

  int DeviceIndex;
  void* Display;
  void* Context;
  void* Surface;
  bool CreationFailed;
  std::string EGLStatus;

private:
  vtkEGLHeadlessRenderWindow(const vtkEGLHeadlessRenderWindow&) = delete;
  void operator=(const vtkEGLHeadlessRenderWindow&) = delete;
};

#endif
