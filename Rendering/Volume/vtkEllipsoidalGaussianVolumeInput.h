/**
 * @class   vtkEllipsoidalGaussianVolumeInput
 * @brief   what the ETF mapper can render of its input, given the ETF set's feature space
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped). The
 * superclass uploads one point array (the mapper's scalar selection) as a 3D
 * texture of at most four components; the shader reads the feature axes from
 * components of that texture. Check() tells whether the set's
 * vtkETFFeatureSpace can be read from it:
 *
 * - each axis read (axis 0, and axis 1 in TWO_FIELDS) names an array that the
 *   input has (an empty name: the active point scalars), and it is the array
 *   the mapper renders (TWO_FIELDS: both axes the same array; two arrays are
 *   combined first with vtkImageAppendComponents);
 * - its component exists (0 <= c < components <= 4); -1, the tuple magnitude,
 *   is not read by the shader;
 * - 3 or 4 components need IndependentComponents on the volume property (VTK
 *   passes no texture scale/bias for dependent RGB(A) data).
 *
 * Any failure is INVALID (an error). A volume with fewer than two voxels along an axis
 * has a box of voxel centres with no volume, so nothing can be drawn: that is
 * EMPTY (a warning, not an error: the input is valid data).
 */
#ifndef vtkEllipsoidalGaussianVolumeInput_h
#define vtkEllipsoidalGaussianVolumeInput_h

#include <string> // For messages

class vtkDataArray;
class vtkETFFeatureSpace;
class vtkImageData;
class vtkVolumeProperty;

class vtkEllipsoidalGaussianVolumeInput
{
public:
  enum Result
  {
    DRAWABLE = 0,
    INVALID = 1,
    EMPTY = 2
  };

  /**
   * Checks the rendered scalars (cellFlag as vtkAbstractMapper::GetScalars
   * gives it) against the feature space; message says why when the result is
   * not DRAWABLE.
   */
  Result Check(vtkImageData* input, vtkDataArray* scalars, int cellFlag, vtkETFFeatureSpace* space,
    vtkVolumeProperty* property, std::string& message);

  /** After DRAWABLE: two-field features (else value and gradient magnitude). */
  bool GetTwoFields() const { return this->TwoFields; }
  /** After DRAWABLE: the texture component of each feature axis. */
  const int* GetComponents() const { return this->Components; }

  /**
   * GL's normalised integer formats store an n-bit value v as v / (2^n - 1)
   * (unsigned) or v / (2^(n-1) - 1) (signed); VTK's texture scale and bias
   * take it as v / 2^n (v / 2^(n-1)). The ratio, (2^n - 1) / 2^n, turns
   * VTK's data value into the true one; 1 for every type VTK uploads as float.
   */
  static float GetTexelCorrection(int dataType);

private:
  bool TwoFields = false;
  int Components[2] = { 0, 1 };
};

#endif
