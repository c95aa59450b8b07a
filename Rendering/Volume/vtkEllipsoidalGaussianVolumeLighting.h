/**
 * @class   vtkEllipsoidalGaussianVolumeLighting
 * @brief   the ETF mapper's gradient-shading uniforms (volume property ShadeOn)
 *
 * Private helper of vtkEllipsoidalGaussianVolumeMapper (not wrapped). When the
 * rendered volume's property has ShadeOn, the shader (shaders/etfLighting.glsl,
 * compiled in with ETF_SHADE) shades each composited colour with Blinn-Phong
 * terms; this class computes, on every render, the uniforms it reads:
 *
 * - the renderer's switched-on lights (at most GetMaximumNumberOfLights() = 6,
 *   as VTK's own volume shader): the unit vector towards each light,
 *   GetTransformedPosition() - GetTransformedFocalPoint() in world space
 *   (headlights, camera lights, scene lights and vtkLightKit's lights alike),
 *   its diffuse and specular colours times its intensity. Lights' ambient
 *   colours are not used (ambient light is white, intensity 1, as in VTK's
 *   headlight shading). A positional light (point or spot) is shaded as a
 *   directional light along its position -> focal point axis (no attenuation,
 *   no cone), lights beyond 6 are not drawn, a light whose position is its
 *   focal point has no direction and is not drawn: each such configuration is
 *   reported once (appended to warnings) until it changes;
 * - the normal matrix (W D)^-T from the shader's gradient (grid axes) to world
 *   space, W the volume's matrix, D the image's direction matrix, and W itself
 *   (the ray direction to world space, for the view vector);
 * - the material: ambient, diffuse, specular and specular power of the volume
 *   property's component 0; the renderer's TwoSidedLighting;
 * - GetNumberOfLights(), the lights used: the mapper compiles it into the
 *   shader (loops of constant trip count), so a change of it rebuilds once;
 * - the gradient band of the homogeneous-region fallback: below
 *   GetShadeBandLow() times (finite range of the component / mean spacing) a
 *   sample is unshaded, above GetShadeBandHigh() times it fully shaded.
 */
#ifndef vtkEllipsoidalGaussianVolumeLighting_h
#define vtkEllipsoidalGaussianVolumeLighting_h

#include <string> // For warnings
#include <vector> // For the uniform names

class vtkDataArray;
class vtkImageData;
class vtkRenderer;
class vtkUniforms;
class vtkVolume;

class vtkEllipsoidalGaussianVolumeLighting
{
public:
  /** The most lights shaded with (the uniform arrays' size). */
  static constexpr int GetMaximumNumberOfLights() { return 6; }
  /** Fallback band, relative to (finite range of the component / mean spacing). */
  static constexpr double GetShadeBandLow() { return 1e-2; }
  static constexpr double GetShadeBandHigh() { return 4e-2; }

  /** The custom uniforms the shaded variant declares. */
  static const std::vector<const char*>& GetUniformNames();
  /** Fragment uniform components they take (vec3 array entries count 4). */
  static int GetNumberOfUniformComponents();

  /**
   * Sets the uniforms for this render of vol by ren; scalars are the rendered
   * array, component the one whose gradient is the normal. Appends a line to
   * warnings when lights cannot be drawn as they are (see the class description).
   */
  void SetUniforms(vtkRenderer* ren, vtkVolume* vol, vtkImageData* input, vtkDataArray* scalars,
    int component, vtkUniforms* uniforms, std::string& warnings);

  /**
   * For a render that shades (shade, the volume property's ShadeOn),
   * SetUniforms(); for one that does not, removes the shaded variant's
   * uniforms from uniforms (only those present: the unshaded shader does not
   * declare them, and a removal of an absent one would rebuild it).
   */
  void Update(bool shade, vtkRenderer* ren, vtkVolume* vol, vtkImageData* input,
    vtkDataArray* scalars, int component, vtkUniforms* uniforms, std::string& warnings);

  /** Lights drawn at the last SetUniforms(). */
  int GetNumberOfLights() const { return this->NumberOfLights; }

private:
  int NumberOfLights = 0;
  std::string Reported; // the light configuration last reported ("" when nothing was)
};

#endif
