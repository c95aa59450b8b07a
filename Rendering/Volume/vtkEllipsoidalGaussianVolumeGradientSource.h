/**
 * @class   vtkEllipsoidalGaussianVolumeGradientSource
 * @brief   which gradient magnitude an ETF render reads: per sample, or uploaded per voxel
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped). On every
 * render Resolve() turns the mapper's GradientMagnitudeSource into what the
 * render reads:
 *
 * - ON_THE_FLY, and every two-field feature space (it has no |grad| axis):
 *   the input's scalars; the shader computes |grad| per sample. The
 *   (value, |grad|) image is released.
 * - UPLOADED: the (value, |grad|) image of
 *   vtkEllipsoidalGaussianVolumeGradientImage, built once per input change.
 *   Where it cannot be built (out of memory) the render stops; the error is
 *   given once per failure, which stays latched until the input changes.
 * - AUTOMATIC: UPLOADED while that image (two float32 a voxel) fits in the
 *   byte limit, ON_THE_FLY otherwise. Where the image cannot be built it
 *   renders what ON_THE_FLY renders instead of nothing, with one warning per
 *   failure (the failure stays latched too: no retry until the input changes).
 *
 * With the uploaded image the blocks' boxes are [min, max] of the voxel value
 * and |grad| over each block and its margin (the two-field boxes of that
 * image, components 0 and 1), which bound the trilinear samples the shader
 * reads: GetBoxInput(), GetRenderedScalars() and GetComponents() say what the
 * block grid, the texel correction and the shader's components are taken from.
 *
 * Messages are returned for the mapper to report; this class prints nothing.
 */
#ifndef vtkEllipsoidalGaussianVolumeGradientSource_h
#define vtkEllipsoidalGaussianVolumeGradientSource_h

#include "vtkEllipsoidalGaussianVolumeGradientImage.h" // For the image (a member)
#include "vtkType.h"                                   // For vtkIdType

#include <string> // For the messages

class vtkDataArray;
class vtkImageData;

class vtkEllipsoidalGaussianVolumeGradientSource
{
public:
  /**
   * Resolves source (a vtkEllipsoidalGaussianVolumeMapper::GradientMagnitudeSources
   * value) with maximumBytes AUTOMATIC's limit, for a render of component of
   * scalars, input's rendered array. False when the render must stop (UPLOADED
   * without its image): error gives the reason, or is empty when this failure
   * was reported already. warning is set, once per failure, when AUTOMATIC
   * falls back to ON_THE_FLY.
   */
  bool Resolve(int source, vtkIdType maximumBytes, bool twoFields, vtkImageData* input,
    vtkDataArray* scalars, int component, std::string& warning, std::string& error);

  /** Whether the last Resolve() chose the uploaded (value, |grad|) image. */
  bool GetUploaded() const { return this->Uploaded; }

  /** The (value, |grad|) image and its counters. */
  vtkEllipsoidalGaussianVolumeGradientImage& GetImage() { return this->Image; }
  const vtkEllipsoidalGaussianVolumeGradientImage& GetImage() const { return this->Image; }

  /** What the block grid is built from: the uploaded image, or input. */
  vtkImageData* GetBoxInput(vtkImageData* input) const;
  /** The array the render reads: the (value, |grad|) array, or scalars. */
  vtkDataArray* GetRenderedScalars(vtkDataArray* scalars) const;
  /** The texture component of each feature axis: 0 and 1 when uploaded, else components. */
  const int* GetComponents(const int* components) const;

private:
  vtkEllipsoidalGaussianVolumeGradientImage Image;
  bool Uploaded = false; // the last resolved render reads the uploaded |grad|
};

#endif
