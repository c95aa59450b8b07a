/**
 * @class   vtkEllipsoidalGaussianVolumeGradientImage
 * @brief   the (value, voxel gradient magnitude) image the ETF mapper uploads
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped), for
 * GradientMagnitudeSource UPLOADED. From the rendered scalars' component c it
 * builds a two-component float32 point array (value, |grad|) on the input's
 * geometry (8 bytes per voxel on the GPU), |grad| computed per voxel with
 * the histogram's definition, the same code: etf::ComputeGradientMagnitudes of
 * Core/GradientMagnitudeField.h (central differences in world units of the
 * spacing, neighbours clamped at the border, NaN where the value or a
 * neighbour is not finite), threaded with vtkSMPTools. The superclass
 * uploads it in place of the input's scalars and the shader reads the
 * features as two components (one fetch a sample), so at voxel centres the
 * shader's |grad| is the histogram's (rounded to float); between voxel
 * centres it is the trilinear interpolation of the voxel magnitudes, which
 * is >= the magnitude of the interpolated gradient that ON_THE_FLY computes
 * (the interpolated gradient is the same convex combination of the voxel
 * gradients, and |sum w_i g_i| <= sum w_i |g_i|).
 *
 * Update() recomputes only when the input, its scalars or the component
 * change (the input's MTime, which includes its arrays', and the array's
 * pointer), never for an ETF edit or a new frame; nor after a failure (out
 * of memory) until one of them changes.
 */
#ifndef vtkEllipsoidalGaussianVolumeGradientImage_h
#define vtkEllipsoidalGaussianVolumeGradientImage_h

#include "vtkFloatArray.h"   // For the array (a vtkSmartPointer member)
#include "vtkImageData.h"    // For the image
#include "vtkSmartPointer.h" // For the image
#include "vtkType.h"         // For vtkMTimeType

#include <string> // For the error

class vtkDataArray;

class vtkEllipsoidalGaussianVolumeGradientImage
{
public:
  vtkEllipsoidalGaussianVolumeGradientImage();
  ~vtkEllipsoidalGaussianVolumeGradientImage();

  /**
   * Rebuild if the input, its scalars or the component changed; true when
   * it tried. When the image cannot be built (out of memory) error says why
   * and GetArray() is null; the failure is remembered: later calls for the
   * same input, scalars and component try nothing, leave error empty (it was
   * reported) and return false.
   */
  bool Update(vtkImageData* input, vtkDataArray* scalars, int component, std::string& error);

  /** The (value, |grad|) array, named as the scalars (null before an Update). */
  vtkFloatArray* GetArray() const { return this->Array; }
  /** The array on the input's geometry (dimensions, origin, spacing, direction). */
  vtkImageData* GetImage() const { return this->Image; }
  /** Recomputations so far (a cost counter for tests). */
  int GetNumberOfComputations() const { return this->Computations; }
  /** Non-finite values of the component read at the last computation. */
  vtkIdType GetNumberOfNonFiniteValues() const { return this->NonFiniteValues; }
  /** Drop the image (its memory) until the next Update. */
  void Release();
  /**
   * Make copy, the mapper's shallow copy of its input, render the
   * (value, |grad|) array in place of rendered, the array it renders now.
   * False when there is nothing to replace (no array, no rendered array, or
   * the copy renders it already). The input itself is never changed.
   */
  bool Substitute(vtkImageData* copy, vtkDataArray* rendered) const;

private:
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkFloatArray> Array;
  vtkDataArray* BuiltScalars = nullptr;
  vtkMTimeType BuiltInputMTime = 0; // includes the scalars' MTime
  bool Failed = false;              // the last try for the Built* failed
  int BuiltComponent = -1;
  int Computations = 0;
  vtkIdType NonFiniteValues = 0;
};

#endif
