/**
 * @class   vtkEllipsoidalGaussianVolumeShader
 * @brief   the ETF mapper's fragment shader replacements, kept on each volume's shader property
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped). VTK 9.1
 * gives a vtkOpenGLGPUVolumeRayCastMapper subclass no virtual shader hooks, so
 * the ETF ray loop goes in as replacements (replaceFirst = true) on the
 * rendered volume's vtkShaderProperty. That property belongs to the volume
 * and to its user, who may clear it or add replacements of their own, and a
 * mapper shared by two volumes sees two properties. Apply() therefore checks
 * the property of the volume being rendered, on every render:
 *
 * - a missing or outdated replacement of an owned tag (cleared, or installed
 *   by this helper for another configuration) is (re)installed silently;
 * - a replacement of an owned tag that this helper did not install (the
 *   user's) is overwritten and reported: the mapper wins, since the ETF model
 *   cannot run without these tags;
 * - a replaceFirst = false replacement of an owned tag is reported: the
 *   mapper's replacement runs first and VTK's own replacements then remove
 *   the tag, so it can never take effect (it is left in place);
 * - replacements of every other tag are left alone (VTK applies them);
 * - custom template code (SetFragmentShaderCode) that lacks an owned tag
 *   cannot carry the ETF model: Apply() returns false with the reason.
 *
 * The detailed check runs when the property's GetShaderMTime() differs from
 * the one recorded after the last check of that property (every change of a
 * replacement or of the custom uniform list bumps it); otherwise Apply() costs
 * one lookup. Properties are remembered through weak pointers.
 *
 * CheckUniformBudget() says whether the mapper's own fragment uniforms, and a
 * reserve for VTK's, fit in the GL's GL_MAX_FRAGMENT_UNIFORM_COMPONENTS
 * (queried once per window): a program over it would not link.
 */
#ifndef vtkEllipsoidalGaussianVolumeShader_h
#define vtkEllipsoidalGaussianVolumeShader_h

#include "vtkEllipsoidalGaussianVolumeFunctions.h" // For the ETF and erf table sizes
#include "vtkEllipsoidalGaussianVolumeLighting.h"  // For the most lights
#include "vtkType.h"                               // For vtkMTimeType
#include "vtkWeakPointer.h"                        // For the remembered properties

#include <string> // For the code
#include <vector> // For the lists

class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkShaderProperty;

class vtkEllipsoidalGaussianVolumeShader
{
public:
  /** What the replacement code depends on (each is a compile-time switch). */
  struct Configuration
  {
    int IntegrationMode = 0; // vtkEllipsoidalGaussianVolumeMapper::IntegrationModes
    bool TwoFields = false;
    bool UploadedGradient = false; // features = texture components 0, 1 = (value, voxel |grad|)
    int Components[2] = { 0, 1 }; // texture component of each feature axis
    bool Skipping = true;
    bool BlockLists = false; // with Skipping: per-block ETF lists (etf_blockMasks)
    bool Shade = false; // gradient shading (etfLighting.glsl)
    int Lights = 0;     // lights shaded with (a loop of constant trip count)
    // The sizes of the helpers' uniform arrays and tables.
    int MaximumLights = vtkEllipsoidalGaussianVolumeLighting::GetMaximumNumberOfLights();
    int MaximumFunctions = vtkEllipsoidalGaussianVolumeFunctions::MaximumFunctions;
    int ErfTableSize = vtkEllipsoidalGaussianVolumeFunctions::ErfTableSize;
    double ErfTableRange = vtkEllipsoidalGaussianVolumeFunctions::ErfTableRange;
    double AdaptiveLength = 1.0; // ADAPTIVE: closed form from this whitened segment length

    bool operator==(const Configuration& o) const
    {
      return this->IntegrationMode == o.IntegrationMode && this->TwoFields == o.TwoFields &&
        this->UploadedGradient == o.UploadedGradient &&
        this->Components[0] == o.Components[0] && this->Components[1] == o.Components[1] &&
        this->Skipping == o.Skipping && this->BlockLists == o.BlockLists && this->Shade == o.Shade && this->Lights == o.Lights &&
        this->MaximumLights == o.MaximumLights && this->MaximumFunctions == o.MaximumFunctions &&
        this->ErfTableSize == o.ErfTableSize && this->ErfTableRange == o.ErfTableRange &&
        this->AdaptiveLength == o.AdaptiveLength;
    }
  };

  /** The tags the mapper replaces (replaceFirst = true), in a fixed order. */
  static const std::vector<std::string>& GetOwnedTags();

  /** Sets the replacement code of every owned tag for a configuration (kept when unchanged). */
  void SetConfiguration(const Configuration& configuration);

  /** The replacement of an owned tag for the current configuration ("" for others). */
  const std::string& GetCode(const std::string& tag) const;

  /**
   * Makes property hold the replacements of the current configuration (see
   * the class description). Appends one line per reported replacement to
   * warnings; returns false, with the reason in error, when the ETF model
   * cannot run on this property.
   */
  bool Apply(vtkShaderProperty* property, std::string& warnings, std::string& error);

  /** Fragment uniform components left to VTK's own uniforms (about 512). */
  static constexpr int GetUniformReserve() { return 512; }
  /**
   * Whether uniformComponents, the mapper's own fragment uniforms, plus
   * GetUniformReserve() fit in window's GL_MAX_FRAGMENT_UNIFORM_COMPONENTS
   * (queried when the window differs from the last one's; without a window,
   * or while the limit is unknown, they fit). False, with the reason in
   * error, when they do not.
   */
  bool CheckUniformBudget(vtkOpenGLRenderWindow* window, int uniformComponents, std::string& error);
  /** The uniformComponents of the last CheckUniformBudget(). */
  int GetUniformComponents() const { return this->UniformComponents; }
  /** GL_MAX_FRAGMENT_UNIFORM_COMPONENTS of the last queried window (0 before). */
  int GetUniformLimit() const { return this->UniformLimit; }

private:
  struct PropertyState
  {
    vtkWeakPointer<vtkShaderProperty> Property;
    vtkMTimeType CheckedTime = 0;
    std::vector<std::string> Installed; // per owned tag, what this helper put there
    std::string Error;                  // the reason the last check failed, if it did
  };

  PropertyState& StateOf(vtkShaderProperty* property);
  bool Check(vtkShaderProperty* property, PropertyState& state, std::string& warnings);

  Configuration Current;
  std::vector<std::string> Code; // per owned tag
  std::vector<PropertyState> States;
  int UniformComponents = 0;
  int UniformLimit = 0;
  vtkWeakPointer<vtkRenderWindow> LimitWindow; // the window UniformLimit was queried from
};

#endif
