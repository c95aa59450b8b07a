#include "vtkEllipsoidalGaussianVolumeSkipping.h"

#include "vtkEndian.h" // For VTK_WORDS_BIGENDIAN
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkUniforms.h"
#include "vtk_glew.h" // For glGetError

#include <algorithm>

namespace
{
// An empty 3D texture object for the window, nearest texels clamped at the edges.
vtkTextureObject* PrepareTexture(
  vtkSmartPointer<vtkTextureObject>& texture, vtkOpenGLRenderWindow* window)
{
  if (!texture)
  {
    texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  texture->SetContext(window);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  return texture;
}

// Uploads width x height x depth texels of data into texture, an empty 3D
// texture object of the renderer's window. vtkTextureObject::Create3DFromRaw
// reports a failed glTexImage3D (e.g. GL_INVALID_VALUE for a texture over
// GL_MAX_3D_TEXTURE_SIZE, or GL_OUT_OF_MEMORY) only in a debug build of VTK:
// the GL errors are checked here (those pending before are dropped first).
bool Upload3D(vtkSmartPointer<vtkTextureObject>& texture, vtkRenderer* ren, int width,
  int height, int depth, int components, int type, void* data, const char* what,
  std::string& error)
{
  error.clear();
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    return false;
  }
  PrepareTexture(texture, window);
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i)
  {
  }
  bool uploaded = texture->Create3DFromRaw(width, height, depth, components, type, data);
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i)
  {
    uploaded = false;
  }
  if (!uploaded)
  {
    error = std::string(what) + " (" + std::to_string(width) + " x " + std::to_string(height) +
      " x " + std::to_string(depth) +
      " texels) did not upload (over GL_MAX_3D_TEXTURE_SIZE, or out of GPU memory).";
  }
  return uploaded;
}
} // namespace

vtkEllipsoidalGaussianVolumeSkipping::vtkEllipsoidalGaussianVolumeSkipping() = default;
vtkEllipsoidalGaussianVolumeSkipping::~vtkEllipsoidalGaussianVolumeSkipping() = default;

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeSkipping::UpdateFlags(
  const vtkEllipsoidalGaussianVolumeFunctions& functions, double opticalDepth, bool lists)
{
  // Lists are built only while they are on: turning them on rebuilds the flags.
  if (this->FlagsValid && functions == this->LastFlagged && (!lists || this->Blocks.HasLists()))
  {
    return false;
  }
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  std::vector<vtkEllipsoidalGaussianVolumeBlocks::Gaussian> gaussians(functions.GetCount());
  for (int j = 0; j < functions.GetCount(); ++j)
  {
    auto& g = gaussians[j];
    functions.GetGaussian(j, g.Center, g.Whitening, g.Tau);
  }
  // The per-ray budget is exact (the shader charges each leap); a list may
  // drop a uniform share of it per block (a ray crosses fewer blocks than
  // nx + ny + nz), and the shader charges that too.
  const int* counts = this->Blocks.GetBlockCounts();
  this->Blocks.ComputeActiveFlags(gaussians, opticalDepth,
    opticalDepth / std::max(1, counts[0] + counts[1] + counts[2]), lists);
  this->LastFlagged = functions;
  this->FlagsValid = true;
  this->ListsUploaded = false;
  this->ExtinctionUploaded = false;
  timer->StopTimer();
  this->LastUpdateSeconds = timer->GetElapsedTime();
  return true;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeSkipping::WorthSkipping() const
{
  const int blocks = this->Blocks.GetNumberOfBlocks();
  return blocks > 0 &&
    static_cast<double>(blocks - this->Blocks.GetNumberOfActiveBlocks()) >=
    MinimumLeapableFraction * blocks;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeSkipping::UploadTextures(vtkRenderer* ren, vtkUniforms* uniforms,
  bool skipping, bool lists, std::vector<std::string>& errors)
{
  std::string error;
  // The lists' upload is part of the update's time (one try a render).
  if (lists && !this->ListsUploaded)
  {
    // New flags, or kept flags whose lists are not on the GPU: a failed
    // upload of an earlier render, or released graphics resources.
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    if (!this->UploadLists(ren, error) && !error.empty())
    {
      errors.push_back(error);
    }
    timer->StopTimer();
    this->LastUpdateSeconds += timer->GetElapsedTime();
  }
  if (!lists || !this->ListsUploaded)
  {
    vtkEllipsoidalGaussianVolumeFunctions::RemoveUniforms(uniforms, { "etf_blockMasks" });
  }
  if (skipping && !this->ExtinctionUploaded)
  {
    if (!this->UploadExtinction(ren, error) && !error.empty())
    {
      errors.push_back(error);
    }
  }
  if (!skipping || !this->ExtinctionUploaded)
  {
    vtkEllipsoidalGaussianVolumeFunctions::RemoveUniforms(uniforms, { "etf_blockExtinction" });
  }
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeSkipping::Uploaded(bool skipping, bool lists) const
{
  return (!skipping || this->ExtinctionUploaded) && (!lists || this->ListsUploaded);
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeSkipping::UploadLists(vtkRenderer* ren, std::string& error)
{
  const int* counts = this->Blocks.GetBlockCounts();
  // Word w of block (i, j, k) is texel (2 i + w, j, k): the words in their
  // order are the texels, and on a little-endian host each word's bytes are
  // its texel's RGBA (least significant in R) as they are.
#ifdef VTK_WORDS_BIGENDIAN
  std::vector<unsigned int> words(this->Blocks.GetLists());
  for (unsigned int& word : words)
  {
    word = ((word & 0xffu) << 24) | ((word & 0xff00u) << 8) | ((word >> 8) & 0xff00u) |
      (word >> 24);
  }
#else
  const std::vector<unsigned int>& words = this->Blocks.GetLists();
#endif
  this->ListsUploaded = Upload3D(this->ListTexture, ren, 2 * counts[0], counts[1], counts[2], 4,
    VTK_UNSIGNED_CHAR, const_cast<unsigned int*>(words.data()), "the block ETF lists (RGBA8)",
    error);
  return this->ListsUploaded;
}

//------------------------------------------------------------------------------
bool vtkEllipsoidalGaussianVolumeSkipping::UploadExtinction(vtkRenderer* ren, std::string& error)
{
  const int* counts = this->Blocks.GetBlockCounts();
  const std::vector<float>& texels = this->Blocks.GetExtinctionTexels();
  this->ExtinctionUploaded = Upload3D(this->ExtinctionTexture, ren, counts[0], counts[1],
    counts[2], 2, VTK_FLOAT, const_cast<float*>(texels.data()),
    "the block extinction bounds (RG32F)", error);
  return this->ExtinctionUploaded;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeSkipping::Bind(vtkUniforms* uniforms, bool skipping, bool lists)
{
  // The textures are bound for the whole render; their units reach the
  // samplers as the int custom uniforms etf_blockMasks and
  // etf_blockExtinction, which VTK sets on every frame (see
  // vtkEllipsoidalGaussianVolumeShader).
  // Only what uploaded (Update() drops the uniform of the others).
  this->BoundLists = lists && this->ListsUploaded ? this->ListTexture.Get() : nullptr;
  this->BoundExtinction =
    skipping && this->ExtinctionUploaded ? this->ExtinctionTexture.Get() : nullptr;
  if (this->BoundLists)
  {
    this->BoundLists->Activate();
    uniforms->SetUniformi("etf_blockMasks", this->BoundLists->GetTextureUnit());
  }
  if (this->BoundExtinction)
  {
    this->BoundExtinction->Activate();
    uniforms->SetUniformi("etf_blockExtinction", this->BoundExtinction->GetTextureUnit());
  }
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeSkipping::Unbind()
{
  if (this->BoundExtinction)
  {
    this->BoundExtinction->Deactivate();
  }
  if (this->BoundLists)
  {
    this->BoundLists->Deactivate();
  }
  this->BoundLists = nullptr;
  this->BoundExtinction = nullptr;
}

//------------------------------------------------------------------------------
void vtkEllipsoidalGaussianVolumeSkipping::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->ListTexture)
  {
    this->ListTexture->ReleaseGraphicsResources(window);
    this->ListsUploaded = false;
  }
  if (this->ExtinctionTexture)
  {
    this->ExtinctionTexture->ReleaseGraphicsResources(window);
    this->ExtinctionUploaded = false;
  }
}
