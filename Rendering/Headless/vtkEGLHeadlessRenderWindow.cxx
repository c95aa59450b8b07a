#include "vtkEGLHeadlessRenderWindow.h"

#include "vtkGenericRenderWindowInteractor.h"
#include "vtkObjectFactory.h"
#include "vtk_glew.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkEGLHeadlessRenderWindow);

namespace
{
#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

/// One display, context and (optional) pbuffer made current together.
struct EGLConnection
{
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext Context = EGL_NO_CONTEXT;
  EGLSurface Surface = EGL_NO_SURFACE;
  std::string Description;
};

/// EGL displays are per-process singletons: eglTerminate would destroy the
/// contexts of every window on the display, so count the users.
std::map<EGLDisplay, int>& displayUsers()
{
  static std::map<EGLDisplay, int> users;
  return users;
}

bool initializeDisplay(EGLDisplay display)
{
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
  {
    return false;
  }
  ++displayUsers()[display];
  return true;
}

void releaseDisplay(EGLDisplay display)
{
  auto found = displayUsers().find(display);
  if (found != displayUsers().end() && --found->second <= 0)
  {
    displayUsers().erase(found);
    eglTerminate(display);
  }
}

bool hasExtension(const char* extensions, const char* name)
{
  if (!extensions)
  {
    return false;
  }
  std::istringstream words(extensions);
  std::string word;
  while (words >> word)
  {
    if (word == name)
    {
      return true;
    }
  }
  return false;
}

std::string eglErrorText()
{
  char text[32];
  std::snprintf(text, sizeof(text), "EGL error 0x%04x", static_cast<unsigned>(eglGetError()));
  return text;
}

/// The first config that can render OpenGL, preferably with pbuffer support.
bool chooseConfig(EGLDisplay display, EGLConfig& config)
{
  for (EGLint surfaceType : { EGL_PBUFFER_BIT, 0 })
  {
    const EGLint attributes[] = { EGL_SURFACE_TYPE, surfaceType, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
      EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
    EGLint count = 0;
    if (eglChooseConfig(display, attributes, &config, 1, &count) && count > 0)
    {
      return true;
    }
  }
  return false;
}

/// Makes the context current surfaceless where allowed, else on a 1x1
/// pbuffer: VTK draws into its own framebuffer objects either way.
bool makeCurrentWithoutWindow(EGLConnection& connection, EGLConfig config)
{
  const char* extensions = eglQueryString(connection.Display, EGL_EXTENSIONS);
  if (hasExtension(extensions, "EGL_KHR_surfaceless_context") &&
    eglMakeCurrent(connection.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, connection.Context))
  {
    return true;
  }
  const EGLint pbufferAttributes[] = { EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE };
  connection.Surface = eglCreatePbufferSurface(connection.Display, config, pbufferAttributes);
  return connection.Surface != EGL_NO_SURFACE &&
    eglMakeCurrent(connection.Display, connection.Surface, connection.Surface, connection.Context);
}

/// The OpenGL version of the current context, from glGetString (GL 1.0, so
/// callable before GLEW loads anything).
bool currentContextIsAtLeast32(std::string& version)
{
  const char* text = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (!text)
  {
    return false;
  }
  version = text;
  int major = 0, minor = 0;
  return std::sscanf(text, "%d.%d", &major, &minor) == 2 && (major > 3 || (major == 3 && minor >= 2));
}

void destroyConnection(EGLConnection& connection)
{
  if (connection.Display == EGL_NO_DISPLAY)
  {
    return;
  }
  if (eglGetCurrentContext() == connection.Context)
  {
    eglMakeCurrent(connection.Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  if (connection.Surface != EGL_NO_SURFACE)
  {
    eglDestroySurface(connection.Display, connection.Surface);
  }
  if (connection.Context != EGL_NO_CONTEXT)
  {
    eglDestroyContext(connection.Display, connection.Context);
  }
  releaseDisplay(connection.Display);
  connection = EGLConnection();
}

/// Initializes the display and creates a current OpenGL 3.2+ core context on
/// it; on failure, cleans up and says why.
bool connectToDisplay(EGLDisplay display, EGLConnection& connection, std::string& why)
{
  if (display == EGL_NO_DISPLAY)
  {
    why = "no display";
    return false;
  }
  if (!initializeDisplay(display))
  {
    why = "eglInitialize failed (" + eglErrorText() + ")";
    return false;
  }
  connection.Display = display;
  EGLConfig config = nullptr;
  if (!eglBindAPI(EGL_OPENGL_API))
  {
    why = "desktop OpenGL is not offered (eglBindAPI)";
  }
  else if (!chooseConfig(display, config))
  {
    why = "no OpenGL-renderable EGL config";
  }
  else
  {
    const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
    connection.Context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    std::string version;
    if (connection.Context == EGL_NO_CONTEXT)
    {
      why = "no OpenGL 3.2 core context (" + eglErrorText() + ")";
    }
    else if (!makeCurrentWithoutWindow(connection, config))
    {
      why = "eglMakeCurrent failed (" + eglErrorText() + ")";
    }
    else if (!currentContextIsAtLeast32(version))
    {
      why = "OpenGL " + version + " is older than 3.2";
    }
    else
    {
      const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
      connection.Description += std::string(": ") + (renderer ? renderer : "?") + ", OpenGL " + version;
      return true;
    }
  }
  destroyConnection(connection);
  return false;
}

/// A display source: a name for messages and how to get the display.
struct DisplayCandidate
{
  std::string Name;
  std::function<EGLDisplay()> Get;
};

/// The candidates in the documented order of preference.
std::vector<DisplayCandidate> displayCandidates(int deviceIndex)
{
  std::vector<DisplayCandidate> candidates;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay =
    reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  auto queryDevices =
    reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto queryDeviceString =
    reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));

  std::vector<EGLDeviceEXT> devices;
  if (getPlatformDisplay && queryDevices && hasExtension(clientExtensions, "EGL_EXT_platform_device"))
  {
    EGLint count = 0;
    if (queryDevices(0, nullptr, &count) && count > 0)
    {
      devices.resize(static_cast<size_t>(count));
      queryDevices(count, devices.data(), &count);
      devices.resize(static_cast<size_t>(count));
    }
  }
  auto deviceCandidate = [&](size_t i) {
    const char* extensions = queryDeviceString ? queryDeviceString(devices[i], EGL_EXTENSIONS) : "";
    EGLDeviceEXT device = devices[i];
    return DisplayCandidate{ "EGL device " + std::to_string(i) + " (" +
        (extensions ? extensions : "") + ")",
      [getPlatformDisplay, device]() {
        return getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      } };
  };
  auto isSoftware = [&](size_t i) {
    return queryDeviceString &&
      hasExtension(queryDeviceString(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software");
  };

  if (deviceIndex >= 0)
  {
    if (static_cast<size_t>(deviceIndex) < devices.size())
    {
      candidates.push_back(deviceCandidate(static_cast<size_t>(deviceIndex)));
    }
    return candidates; // an explicit device is not silently replaced by another
  }
  for (size_t i = 0; i < devices.size(); ++i)
  {
    if (!isSoftware(i))
    {
      candidates.push_back(deviceCandidate(i));
    }
  }
  if (getPlatformDisplay && hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
  {
    candidates.push_back({ "Mesa surfaceless platform", [getPlatformDisplay]() {
                            return getPlatformDisplay(
                              EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
                          } });
  }
  candidates.push_back({ "EGL_DEFAULT_DISPLAY", []() { return eglGetDisplay(EGL_DEFAULT_DISPLAY); } });
  for (size_t i = 0; i < devices.size(); ++i)
  {
    if (isSoftware(i))
    {
      candidates.push_back(deviceCandidate(i));
    }
  }
  return candidates;
}

/// Tries every candidate in turn; on failure `report` lists each reason.
bool connect(int deviceIndex, EGLConnection& connection, std::string& report)
{
  auto candidates = displayCandidates(deviceIndex);
  if (candidates.empty())
  {
    report = deviceIndex >= 0 ? "EGL device " + std::to_string(deviceIndex) + " does not exist"
                              : "no EGL display or device";
    return false;
  }
  report.clear();
  for (const auto& candidate : candidates)
  {
    std::string why;
    connection.Description = candidate.Name;
    if (connectToDisplay(candidate.Get(), connection, why))
    {
      return true;
    }
    report += (report.empty() ? "" : "; ") + candidate.Name + ": " + why;
  }
  return false;
}
} // namespace

//------------------------------------------------------------------------------
vtkEGLHeadlessRenderWindow::vtkEGLHeadlessRenderWindow()
  : DeviceIndex(-1)
  , Display(nullptr)
  , Context(nullptr)
  , Surface(nullptr)
  , CreationFailed(false)
{
  // Nothing to show: VTK's display framebuffer is where pixels are read from.
  this->FrameBlitMode = NoBlit;
  this->OwnContext = 1;
}

//------------------------------------------------------------------------------
vtkEGLHeadlessRenderWindow::~vtkEGLHeadlessRenderWindow()
{
  // The base destructor would call only its own Finalize, without a context.
  this->Finalize();
}

//------------------------------------------------------------------------------
bool vtkEGLHeadlessRenderWindow::IsEGLUsable()
{
  // Keep whatever context the caller has current.
  EGLDisplay previousDisplay = eglGetCurrentDisplay();
  EGLContext previousContext = eglGetCurrentContext();
  EGLSurface previousDraw = eglGetCurrentSurface(EGL_DRAW);
  EGLSurface previousRead = eglGetCurrentSurface(EGL_READ);
  EGLConnection probe;
  std::string report;
  bool usable = connect(-1, probe, report);
  destroyConnection(probe);
  if (previousContext != EGL_NO_CONTEXT)
  {
    eglMakeCurrent(previousDisplay, previousDraw, previousRead, previousContext);
  }
  return usable;
}

//------------------------------------------------------------------------------
bool vtkEGLHeadlessRenderWindow::CreateEGLContext()
{
  if (this->Context)
  {
    this->MakeCurrent();
    return true;
  }
  if (this->CreationFailed)
  {
    return false; // reported once already
  }
  EGLConnection connection;
  std::string report;
  if (connect(this->DeviceIndex, connection, report))
  {
    this->Display = connection.Display;
    this->Context = connection.Context;
    this->Surface = connection.Surface;
    this->EGLStatus = connection.Description;
    this->ContextCreationTime.Modified();
    return true;
  }
  this->EGLStatus = "EGL unusable: " + report;
  this->CreationFailed = true;
  vtkErrorMacro(<< "Cannot render headless: " << this->EGLStatus);
  return false;
}

//------------------------------------------------------------------------------
void vtkEGLHeadlessRenderWindow::DestroyEGLContext()
{
  EGLConnection connection;
  connection.Display = this->Display;
  connection.Context = this->Context;
  connection.Surface = this->Surface ? this->Surface : EGL_NO_SURFACE;
  destroyConnection(connection);
  this->Display = nullptr;
  this->Context = nullptr;
  this->Surface = nullptr;
}

//------------------------------------------------------------------------------
void vtkEGLHeadlessRenderWindow::Initialize()
{
  if (this->CreateEGLContext() && !this->Initialized)
  {
    this->OpenGLInit();
  }
}

//------------------------------------------------------------------------------
void vtkEGLHeadlessRenderWindow::Render()
{
  // vtkGenericOpenGLRenderWindow::Render initializes OpenGL before it makes
  // the context current: create and bind it first.
  if (this->CreateEGLContext())
  {
    this->Superclass::Render();
  }
}

//------------------------------------------------------------------------------
void vtkEGLHeadlessRenderWindow::MakeCurrent()
{
  if (this->Context && eglGetCurrentContext() != this->Context)
  {
    EGLSurface surface = this->Surface ? this->Surface : EGL_NO_SURFACE;
    if (!eglMakeCurrent(this->Display, surface, surface, this->Context))
    {
      vtkErrorMacro(<< "eglMakeCurrent failed: " << eglErrorText());
    }
  }
}

//------------------------------------------------------------------------------
void vtkEGLHeadlessRenderWindow::ReleaseCurrent()
{
  if (this->Context && eglGetCurrentContext() == this->Context)
  {
    eglMakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

//------------------------------------------------------------------------------
bool vtkEGLHeadlessRenderWindow::IsCurrent()
{
  return this->Context && eglGetCurrentContext() == this->Context;
}

//------------------------------------------------------------------------------
int vtkEGLHeadlessRenderWindow::SupportsOpenGL()
{
  return (this->Context || IsEGLUsable()) ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkEGLHeadlessRenderWindow::IsDirect()
{
  return this->Context ? 1 : 0;
}

//------------------------------------------------------------------------------
void vtkEGLHeadlessRenderWindow::Finalize()
{
  if (this->Context)
  {
    this->MakeCurrent();
    this->ReleaseGraphicsResources(this);
    this->DestroyEGLContext();
  }
}

//------------------------------------------------------------------------------
int vtkEGLHeadlessRenderWindow::ReadPixels(
  const vtkRecti& rect, int front, int glFormat, int glType, void* data, int right)
{
  if (!this->Context || !this->Initialized)
  {
    vtkErrorMacro(<< "Nothing to read: call Render() first.");
    return VTK_ERROR;
  }
  return this->Superclass::ReadPixels(rect, front, glFormat, glType, data, right);
}

//------------------------------------------------------------------------------
vtkRenderWindowInteractor* vtkEGLHeadlessRenderWindow::MakeRenderWindowInteractor()
{
  this->Interactor = vtkGenericRenderWindowInteractor::New();
  this->Interactor->SetRenderWindow(this);
  return this->Interactor;
}

//------------------------------------------------------------------------------
void vtkEGLHeadlessRenderWindow::OpenGLInitContext()
{
  this->ContextCreationTime.Modified();
  if (this->Initialized)
  {
    return;
  }
  if (!this->IsCurrent())
  {
    vtkErrorMacro(<< "OpenGL initialization needs the EGL context; call Render() first.");
    return;
  }
  // GLX-only GLEW: the core entry points load (through glvnd's dispatch,
  // which also serves EGL contexts) before glxewInit fails for want of an X
  // display. Only a failure before that point matters.
  GLenum result = glewInit();
  if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY)
  {
    vtkErrorMacro(<< "OpenGL entry points could not be loaded: "
                  << reinterpret_cast<const char*>(glewGetErrorString(result)));
    return;
  }
  if (!GLEW_VERSION_3_2 || !glGenFramebuffers || !glBlitFramebuffer)
  {
    vtkErrorMacro(<< "OpenGL 3.2 entry points are missing in this context.");
    return;
  }
  this->GlewInitValid = true;
  this->Initialized = true;

  // As vtkOpenGLRenderWindow does: query the line width limit once.
  GLfloat lineWidthRange[2] = { 1.0f, 1.0f };
  this->MaximumHardwareLineWidth = 1.0f;
  glGetFloatv(this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE,
    lineWidthRange);
  if (glGetError() == GL_NO_ERROR)
  {
    this->MaximumHardwareLineWidth = lineWidthRange[1];
  }
}

//------------------------------------------------------------------------------
void vtkEGLHeadlessRenderWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DeviceIndex: " << this->DeviceIndex << "\n";
  os << indent << "Display: " << this->Display << "\n";
  os << indent << "Context: " << this->Context << "\n";
  os << indent << "Surface: " << this->Surface << "\n";
  os << indent << "CreationFailed: " << (this->CreationFailed ? "true" : "false") << "\n";
  os << indent << "EGLStatus: " << this->EGLStatus << "\n";
}
