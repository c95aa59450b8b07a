/**
 * @class   vtkEllipsoidalGaussianVolumeSkipping
 * @brief   the empty-space-skipping GPU resources of the ETF mapper
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped). It owns
 * the block grid (vtkEllipsoidalGaussianVolumeBlocks) and the two textures the
 * skipping shader reads: the blocks' extinction bounds (kappa_b, and what the
 * list drops) as an RG32F texture of (nx, ny, nz) texels, and, with
 * BlockFunctionLists, the block ETF lists as an RGBA8 texture of
 * (2 nx, ny, nz) texels. The flags are recomputed when the drawn ETFs change
 * (or after InvalidateFlags()), each texture is uploaded once after that and
 * bound around the superclass's render (Bind() / Unbind()).
 *
 * GL errors are returned as messages for the mapper to report.
 */
#ifndef vtkEllipsoidalGaussianVolumeSkipping_h
#define vtkEllipsoidalGaussianVolumeSkipping_h

#include "vtkEllipsoidalGaussianVolumeBlocks.h"    // For the blocks (a member)
#include "vtkEllipsoidalGaussianVolumeFunctions.h" // For the last flagged ETFs (a member)
#include "vtkSmartPointer.h"                       // For the textures

#include <string> // For the errors
#include <vector> // For the errors

class vtkRenderer;
class vtkTextureObject;
class vtkUniforms;
class vtkWindow;

class vtkEllipsoidalGaussianVolumeSkipping
{
public:
  vtkEllipsoidalGaussianVolumeSkipping();
  ~vtkEllipsoidalGaussianVolumeSkipping();

  vtkEllipsoidalGaussianVolumeBlocks& GetBlocks() { return this->Blocks; }
  const vtkEllipsoidalGaussianVolumeBlocks& GetBlocks() const { return this->Blocks; }

  /** The next UpdateFlags() recomputes the flags (new boxes, another ETF set). */
  void InvalidateFlags() { this->FlagsValid = false; }
  /** Whether the flags (and lists) describe the last drawn ETFs. */
  bool GetFlagsValid() const { return this->FlagsValid; }

  /**
   * Recompute the blocks' flags (and lists when lists) when the drawn ETFs
   * (functions) changed or were invalidated, with opticalDepth the per-ray
   * budget; true when recomputed (a block update, which took
   * GetLastUpdateSeconds()). Call it before UploadTextures().
   */
  bool UpdateFlags(
    const vtkEllipsoidalGaussianVolumeFunctions& functions, double opticalDepth, bool lists);

  /**
   * Whether the skipping shader can pay for itself: at least
   * MinimumLeapableFraction of the blocks are not active (a ray may leap one
   * whole along its diagonal). Where almost every block is active (the
   * tooth's default suggestions: 98%, their tails reach its noisy
   * background), rays leap almost nothing and the block bookkeeping only
   * costs (measured there: frames took 1.06x ANALYTIC, 1.16x ADAPTIVE of the
   * unskipped ones, with pending leaps), so the mapper
   * builds the shader without skipping. Needs valid flags. 1/16 is a chosen
   * value between the measured cases (the tooth, 1.9% leapable, loses; the
   * Engine, 67%, gains 1.7-2x); the break-even was not measured.
   */
  bool WorthSkipping() const;
  static constexpr double MinimumLeapableFraction = 1.0 / 16.0;

  /**
   * Upload what this render reads, for the flags of the last UpdateFlags():
   * the lists when lists (their upload time added to
   * GetLastUpdateSeconds()), the extinction bounds when skipping; a texture
   * not read is dropped from uniforms. Each texture this render reads and
   * that is not on the GPU is uploaded once (a failure is retried at the
   * next render, not in this one) and its failure appended to errors: one
   * error per failed texture per render. The uniform of a texture that did
   * not upload is dropped.
   */
  void UploadTextures(vtkRenderer* ren, vtkUniforms* uniforms, bool skipping, bool lists,
    std::vector<std::string>& errors);
  /** Whether the textures the render reads (per skipping, lists) are on the GPU. */
  bool Uploaded(bool skipping, bool lists) const;
  /** Seconds of the last flag update (the flags and the lists' upload). */
  double GetLastUpdateSeconds() const { return this->LastUpdateSeconds; }

  /**
   * Activate the textures the render reads that uploaded (the lists when
   * lists, the extinction bounds when skipping; never one whose upload
   * failed) and give their units to
   * the samplers etf_blockMasks and etf_blockExtinction of uniforms.
   */
  void Bind(vtkUniforms* uniforms, bool skipping, bool lists);
  /** Deactivate what Bind() activated. */
  void Unbind();

  void ReleaseGraphicsResources(vtkWindow* window);

private:
  // False (with an error, none without a GL window) when not uploaded.
  bool UploadLists(vtkRenderer* ren, std::string& error);
  bool UploadExtinction(vtkRenderer* ren, std::string& error);

  vtkEllipsoidalGaussianVolumeBlocks Blocks;
  vtkEllipsoidalGaussianVolumeFunctions LastFlagged;
  bool FlagsValid = false;
  double LastUpdateSeconds = 0.0;
  // Each uploaded when the flags change (its flag false) and bound around
  // the superclass's render.
  vtkSmartPointer<vtkTextureObject> ListTexture;
  bool ListsUploaded = false;
  vtkSmartPointer<vtkTextureObject> ExtinctionTexture;
  bool ExtinctionUploaded = false;
  vtkTextureObject* BoundLists = nullptr;
  vtkTextureObject* BoundExtinction = nullptr;
};

#endif
