/**
 * @class   vtkETFFeatureSpace
 * @brief   the 2D feature space an ETF set lives in: one definition for the
 *          histogram, the fit, the ETF set (and its JSON), the GPU mapper and
 *          the CPU reference
 *
 * VALUE_GRADIENT_MAGNITUDE (initial value): axis 0 is the value of component
 * GetArrayComponent(0) of the point array GetArrayName(0) (empty: the active
 * scalars) in data units; axis 1 is its gradient magnitude in world units by
 * central differences (Core/FeatureSpace.h, Documentation/feature-space.md).
 *
 * TWO_FIELDS: axis a is component GetArrayComponent(a) of the point array
 * GetArrayName(a); a component of -1 is the magnitude of the tuple. The GPU
 * mapper renders TWO_FIELDS only as components 0 and 1 of one array (its
 * input scalars); vtkImageAppendComponents combines two arrays into one.
 *
 * Axis labels (GetAxisLabel) are for display only and never take part in
 * IsCompatible: two feature spaces are compatible when their modes, array
 * names (an empty name matches any) and components agree.
 */
#ifndef vtkETFFeatureSpace_h
#define vtkETFFeatureSpace_h

#include "vtkObject.h"
#include "vtketfCommonTransferFunctionModule.h" // For export macro

#include <string> // For the names

class VTKETFCOMMONTRANSFERFUNCTION_EXPORT vtkETFFeatureSpace : public vtkObject
{
public:
  static vtkETFFeatureSpace* New();
  vtkTypeMacro(vtkETFFeatureSpace, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    VALUE_GRADIENT_MAGNITUDE = 0,
    TWO_FIELDS = 1
  };

  /**
   * The kind of feature space. Initial value VALUE_GRADIENT_MAGNITUDE. Another
   * value is an error and is ignored (not clamped: a clamped mode would be a
   * different feature space, silently).
   */
  void SetMode(int mode);
  /** The kind of feature space (VALUE_GRADIENT_MAGNITUDE or TWO_FIELDS). */
  vtkGetMacro(Mode, int);
  /** Set the mode to VALUE_GRADIENT_MAGNITUDE. */
  void SetModeToValueGradientMagnitude() { this->SetMode(VALUE_GRADIENT_MAGNITUDE); }
  /** Set the mode to TWO_FIELDS. */
  void SetModeToTwoFields() { this->SetMode(TWO_FIELDS); }
  /** "ValueGradientMagnitude" or "TwoFields" (the names saved in JSON). */
  const char* GetModeAsString() const;
  /** The mode for a name of GetModeAsString(); -1 when the name is unknown. */
  static int GetModeFromString(const char* name);

  /**
   * The point array feeding axis 0 or 1 (in VALUE_GRADIENT_MAGNITUDE only axis
   * 0 is read). Empty (initial value) means the active scalars.
   */
  void SetArrayName(int axis, const char* name) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The point array of an axis; "" for the active scalars. */
  const char* GetArrayName(int axis) const VTK_EXPECTS(0 <= axis && axis < 2);
  /** The component of the axis' array; -1 is the tuple magnitude. Initial value 0 and 1. */
  void SetArrayComponent(int axis, int component) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The component of the axis' array (-1: the tuple magnitude). */
  int GetArrayComponent(int axis) const VTK_EXPECTS(0 <= axis && axis < 2);

  /**
   * A display label for an axis, e.g. "density [HU]". Empty (initial value)
   * lets GetAxisLabel derive one from the mode and arrays.
   */
  void SetAxisLabel(int axis, const char* label) VTK_EXPECTS(0 <= axis && axis < 2);
  /** The label given with SetAxisLabel, or one derived from the mode and arrays. */
  std::string GetAxisLabel(int axis) const VTK_EXPECTS(0 <= axis && axis < 2);
  /** The label given with SetAxisLabel only ("" when none was given). */
  const char* GetExplicitAxisLabel(int axis) const VTK_EXPECTS(0 <= axis && axis < 2);

  /**
   * True when ETFs defined in this space mean the same thing in other: same
   * mode, same components of the axes read, array names equal or one empty.
   */
  bool IsCompatible(vtkETFFeatureSpace* other) const;
  /** Equal in every field, labels included. */
  bool IsEqual(vtkETFFeatureSpace* other) const;
  /** A one-line description for messages, e.g. "value of 'density'[0] x |grad|". */
  std::string Describe() const;

  /** Copy every field from other (Modified only when something changes). */
  void DeepCopy(vtkETFFeatureSpace* other);
  /** Back to the initial values. */
  void Reset();

protected:
  vtkETFFeatureSpace();
  ~vtkETFFeatureSpace() override;

  int Mode = VALUE_GRADIENT_MAGNITUDE;
  std::string ArrayNames[2];
  int ArrayComponents[2] = { 0, 1 };
  std::string AxisLabels[2];

private:
  vtkETFFeatureSpace(const vtkETFFeatureSpace&) = delete;
  void operator=(const vtkETFFeatureSpace&) = delete;
};

#endif
