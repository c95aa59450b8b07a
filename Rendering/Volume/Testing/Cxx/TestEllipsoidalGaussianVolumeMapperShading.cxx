// Gradient shading (volume property ShadeOn), closed form on a lit slab.
// The volume is a ramp f = 16 (i - 8) along its x axis, clamped to [0, 240]
// (gradient 16 per unit, exact away from the kinks at i = 8 and 23, fully
// shaded: above 4% of range / spacing), turned by RotateY(30) about its
// centre, seen straight down -z with a parallel camera (v = +z); one ETF on
// the middle of the ramp (value 120 +- 16, 6 sigma from the kinks) with colour c. With one ETF
// every composited colour is c, so a pixel is A c unshaded and
// A clamp(c (ka + kd sum Ld max(0, n.l)) + ks sum [n.l > 0] Ls max(0, n.h)^p)
// shaded, A the pixel's alpha, n = -grad/|grad| = -(cos30, 0, -sin30) (turned
// towards v with two-sided lighting), h = normalize(l + v). Checked on every
// pixel with 0.05 < A < 0.99 against that prediction from the unshaded image's
// alpha, within 2/255 (8-bit read-back; the measured maximum is printed), for:
// the headlight, a scene light, a light from behind the surface (ambient
// only), both lights, both switched off (ambient only), the mirrored ramp with two-sided lighting on and off,
// vtkLightKit's five lights, and the same in TWO_FIELDS mode (the gradient of
// the first field). Also: ShadeOff/On/Off/On gives exactly the two images
// and one shader build per toggle; ETF edits, a moved light and a camera
// orbit while shaded rebuild nothing, a second light (the light count is
// compile-time) rebuilds once; ka = 1, kd = ks = 0 is the unshaded
// image; a weak gradient inside the fallback band is blended with the
// smoothstep weight; a homogeneous volume (gradient 0) is unshaded and finite; opacity
// is the same shaded or not; more than 6 lights and a positional light are
// reported once. Run under xvfb-run.
#include "etfMapperTestScene.h"
#include "etfMessageObserver.h"
#include "etfTestUtilities.h"

#include "vtkETFFeatureSpace.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMath.h"

#include <cstdio>
#include <vector>

namespace
{
using etf_test::MaxDifference;
using etf_test::Scene;

constexpr double Tolerance = 2.0 / 255.0;
const double Color[3] = { 0.9, 0.6, 0.3 };

struct Material
{
  double Ambient = 0.15, Diffuse = 0.7, Specular = 0.4, Power = 2.0;
};

// The ramp (sign +1: f = 16 (i - 8), -1: 240 - 16 (i - 8), clamped to [0, 240]),
// as unsigned char, or as the first component of a two-component float array
// (second component 50).
vtkSmartPointer<vtkImageData> MakeRamp(int sign, bool twoFields = false, double slope = 16.0,
  double start = 8.0, double top = 240.0)
{
  auto ramp = [=](int i) {
    const double up = std::min(top, std::max(0.0, slope * (i - start)));
    return sign > 0 ? up : top - up;
  };
  if (!twoFields)
  {
    return etf_test::MakeVolume([ramp](int i, int, int) { return ramp(i); });
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(32, 32, 32);
  image->AllocateScalars(VTK_FLOAT, 2);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  vtkIdType id = 0;
  for (int k = 0; k < 32; ++k)
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i, ++id)
      {
        scalars->SetComponent(id, 0, ramp(i));
        scalars->SetComponent(id, 1, 50.0);
      }
  return image;
}

void SetUp(Scene& scene, const Material& m, bool twoFields = false, double value = 120.0,
  double gradient = 16.0)
{
  scene.Volume->SetOrigin(15.5, 15.5, 15.5);
  scene.Volume->RotateY(30.0);
  const double center[2] = { value, twoFields ? 50.0 : gradient };
  const double covariance[3] = { 256.0, 0.0, 100.0 };
  scene.Functions->AddFunction(center, covariance, 0.3, Color);
  scene.Property->SetAmbient(m.Ambient);
  scene.Property->SetDiffuse(m.Diffuse);
  scene.Property->SetSpecular(m.Specular);
  scene.Property->SetSpecularPower(m.Power);
  if (twoFields)
  {
    scene.Functions->GetFeatureSpace()->SetModeToTwoFields();
  }
}

// The closed-form shaded colour for world normal n (unit, before the
// two-sided turn) under the renderer's switched-on lights, view v = +z.
void Predict(vtkRenderer* renderer, const Material& m, double n[3], bool twoSided,
  double shaded[3], double* diffuseSum = nullptr, double* specularSum = nullptr)
{
  const double v[3] = { 0.0, 0.0, 1.0 };
  double normal[3] = { n[0], n[1], n[2] };
  if (twoSided && vtkMath::Dot(normal, v) < 0.0)
  {
    vtkMath::MultiplyScalar(normal, -1.0);
  }
  double diffuse[3] = { 0, 0, 0 }, specular[3] = { 0, 0, 0 };
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    double p[3], f[3], l[3], h[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    vtkMath::Subtract(p, f, l);
    vtkMath::Normalize(l);
    vtkMath::Add(l, v, h);
    vtkMath::Normalize(h);
    const double nl = vtkMath::Dot(normal, l), nh = vtkMath::Dot(normal, h);
    if (nl <= 0.0)
    {
      continue;
    }
    for (int c = 0; c < 3; ++c)
    {
      diffuse[c] += nl * light->GetDiffuseColor()[c] * light->GetIntensity();
      specular[c] += (nh > 0.0 ? std::pow(nh, m.Power) : 0.0) * light->GetSpecularColor()[c] *
        light->GetIntensity();
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    shaded[c] = std::min(1.0,
      std::max(0.0, Color[c] * (m.Ambient + m.Diffuse * diffuse[c]) + m.Specular * specular[c]));
  }
  if (diffuseSum)
  {
    *diffuseSum = diffuse[0];
  }
  if (specularSum)
  {
    *specularSum = specular[0];
  }
}

struct Agreement
{
  int Pixels = 0;
  double Maximum = 0.0;      // max |shaded - A clamp(...)| over RGB
  double AlphaChange = 0.0;  // max |alpha shaded - alpha unshaded|
  double UnshadedError = 0.0; // max |unshaded - A c|
};

Agreement Compare(const std::vector<float>& off, const std::vector<float>& on, const double shaded[3])
{
  Agreement a;
  for (size_t p = 0; p + 3 < off.size(); p += 4)
  {
    const double alpha = off[p + 3];
    a.AlphaChange = std::max(a.AlphaChange, std::fabs(static_cast<double>(on[p + 3]) - alpha));
    if (alpha < 0.05 || alpha > 0.99)
    {
      continue;
    }
    ++a.Pixels;
    for (int c = 0; c < 3; ++c)
    {
      a.Maximum = std::max(a.Maximum, std::fabs(on[p + c] - alpha * shaded[c]));
      a.UnshadedError = std::max(a.UnshadedError, std::fabs(off[p + c] - alpha * Color[c]));
    }
  }
  return a;
}

// Renders unshaded and shaded and checks the shaded image against the closed form.
void CheckCase(Scene& scene, const Material& m, int sign, bool twoSided, const char* what)
{
  scene.Renderer->SetTwoSidedLighting(twoSided);
  scene.Property->ShadeOff();
  const std::vector<float> off = scene.Render();
  scene.Property->ShadeOn();
  const std::vector<float> on = scene.Render();
  const double angle = vtkMath::RadiansFromDegrees(30.0);
  double n[3] = { -sign * std::cos(angle), 0.0, sign * std::sin(angle) };
  double shaded[3], diffuse = 0.0, specular = 0.0;
  Predict(scene.Renderer, m, n, twoSided, shaded, &diffuse, &specular);
  const Agreement a = Compare(off, on, shaded);
  const int centre = etf_test::PixelAt(15.5, 15.5);
  std::printf("%s: %d light(s), sum Ld n.l %.4f, sum Ls (n.h)^p %.4f -> shaded colour (%.4f %.4f "
              "%.4f); centre pixel off (%.3f %.3f %.3f a %.3f) on (%.3f %.3f %.3f a %.3f); %d "
              "pixels, max |on - A shaded| %.4f <= %.4f, max |off - A c| %.4f, max alpha change "
              "%.4f\n",
    what, scene.Mapper->GetNumberOfShadingLights(), diffuse, specular, shaded[0], shaded[1],
    shaded[2], off[centre], off[centre + 1], off[centre + 2], off[centre + 3], on[centre],
    on[centre + 1], on[centre + 2], on[centre + 3], a.Pixels, a.Maximum, Tolerance,
    a.UnshadedError, a.AlphaChange);
  ETF_CHECK(a.Pixels > 1000);
  ETF_CHECK(a.Maximum <= Tolerance);
  ETF_CHECK(a.UnshadedError <= Tolerance);
  ETF_CHECK(a.AlphaChange <= 1.0 / 255.0); // shading leaves opacity alone
  ETF_CHECK(etf_test::AllFinite(on));
}

vtkSmartPointer<vtkLight> SceneLight(double dx, double dz, double intensity)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightTypeToSceneLight();
  light->SetFocalPoint(15.5, 15.5, 15.5);
  light->SetPosition(15.5 + 50.0 * dx, 15.5, 15.5 + 50.0 * dz);
  light->SetDiffuseColor(1.0, 0.9, 0.8);
  light->SetSpecularColor(1.0, 1.0, 1.0);
  light->SetIntensity(intensity);
  return light;
}

void TestClosedForm(bool twoFields)
{
  const Material m;
  const char* mode = twoFields ? "two fields" : "value-gradient";
  for (int sign : { 1, -1 })
  {
    auto image = MakeRamp(sign, twoFields);
    Scene scene(image, 0.5);
    SetUp(scene, m, twoFields);
    vtkNew<etf_test::MessageObserver> messages;
    messages->Observe(scene.Mapper);
    char what[200];
    std::snprintf(what, sizeof(what), "%s, ramp %+d, headlight", mode, sign);
    CheckCase(scene, m, sign, true, what);
    ETF_CHECK(scene.Mapper->GetNumberOfShadingLights() == 1);
    if (sign < 0)
    {
      // One-sided: the normal faces away from the headlight: ambient only.
      std::snprintf(what, sizeof(what), "%s, ramp -1, headlight, one-sided", mode);
      CheckCase(scene, m, sign, false, what);
      ETF_CHECK(messages->GetWarnings() == 0 && messages->GetErrors() == 0);
      continue;
    }
    scene.Renderer->RemoveAllLights();
    scene.Renderer->AddLight(SceneLight(-1.0, 1.0, 0.9));
    std::snprintf(what, sizeof(what), "%s, scene light towards (-1, 0, 1)", mode);
    CheckCase(scene, m, sign, true, what);
    scene.Renderer->RemoveAllLights();
    scene.Renderer->AddLight(SceneLight(1.0, 0.2, 1.0));
    std::snprintf(what, sizeof(what), "%s, scene light behind the surface (ambient only)", mode);
    CheckCase(scene, m, sign, true, what);
    scene.Renderer->RemoveAllLights();
    vtkNew<vtkLight> head;
    head->SetLightTypeToHeadlight();
    scene.Renderer->AddLight(head);
    auto side = SceneLight(-1.0, 1.0, 0.9);
    scene.Renderer->AddLight(side);
    std::snprintf(what, sizeof(what), "%s, headlight + scene light", mode);
    CheckCase(scene, m, sign, true, what);
    ETF_CHECK(scene.Mapper->GetNumberOfShadingLights() == 2);
    // (Without AutomaticLightCreationOff VTK adds a headlight when none is on.)
    scene.Renderer->AutomaticLightCreationOff();
    head->SwitchOff();
    side->SwitchOff();
    std::snprintf(what, sizeof(what), "%s, every light switched off (ambient only)", mode);
    CheckCase(scene, m, sign, true, what);
    ETF_CHECK(scene.Mapper->GetNumberOfShadingLights() == 0);
    scene.Renderer->AutomaticLightCreationOn();
    scene.Renderer->RemoveAllLights();
    vtkNew<vtkLightKit> kit;
    kit->AddLightsToRenderer(scene.Renderer);
    scene.Render(); // the kit's camera lights follow the camera at render time
    std::snprintf(what, sizeof(what), "%s, vtkLightKit", mode);
    CheckCase(scene, m, sign, true, what);
    ETF_CHECK(scene.Mapper->GetNumberOfShadingLights() == 5); // key, fill, head, two back lights
    ETF_CHECK(messages->GetWarnings() == 0 && messages->GetErrors() == 0);
  }
}

// Toggling: exactly the two images, one build per toggle; edits, a moved light
// and an orbit while shaded change uniforms only.
void TestToggleAndEdits()
{
  const Material m;
  auto image = MakeRamp(1);
  Scene scene(image, 0.5);
  SetUp(scene, m);
  const std::vector<float> off = scene.Render();
  int builds = scene.Mapper->GetNumberOfShaderBuilds();
  scene.Property->ShadeOn();
  const std::vector<float> on = scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1);
  scene.Property->ShadeOff();
  const std::vector<float> offAgain = scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 2);
  scene.Property->ShadeOn();
  const std::vector<float> onAgain = scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 3);
  scene.Render();
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 3);
  std::printf("toggle: off vs on max difference %.4f; off/off %.2e, on/on %.2e; builds %d -> %d\n",
    MaxDifference(off, on), MaxDifference(off, offAgain), MaxDifference(on, onAgain), builds,
    scene.Mapper->GetNumberOfShaderBuilds());
  ETF_CHECK(MaxDifference(off, on) > 0.1);
  ETF_CHECK(MaxDifference(off, offAgain) == 0.0 && MaxDifference(on, onAgain) == 0.0);

  // Edits while shaded: no rebuild, no upload; the new colour is shaded too.
  builds = scene.Mapper->GetNumberOfShaderBuilds();
  const int uploads = scene.Mapper->GetNumberOfVolumeUploads();
  scene.Functions->Translate(0, 40.0, 0.0);
  const std::vector<float> moved = scene.Render();
  ETF_CHECK(MaxDifference(moved, on) > 0.05);
  scene.Functions->Undo();
  scene.Functions->SetColor(0, 0.2, 0.5, 0.9);
  const std::vector<float> recoloured = scene.Render();
  scene.Functions->Undo();
  ETF_CHECK(MaxDifference(recoloured, on) > 0.05);
  scene.Renderer->GetActiveCamera()->Azimuth(20.0);
  scene.Render();
  scene.Renderer->GetActiveCamera()->Azimuth(-20.0);
  vtkNew<vtkLight> moving;
  moving->SetLightTypeToSceneLight();
  moving->SetFocalPoint(15.5, 15.5, 15.5);
  moving->SetPosition(-34.5, 15.5, 65.5);
  scene.Renderer->RemoveAllLights();
  scene.Renderer->AddLight(moving);
  const std::vector<float> lit1 = scene.Render();
  moving->SetPosition(15.5, 15.5, 65.5);
  const std::vector<float> lit2 = scene.Render();
  std::printf("shaded edits: translate %.3f, colour %.3f, moved light %.3f; builds %d -> %d, "
              "uploads %d -> %d\n",
    MaxDifference(moved, on), MaxDifference(recoloured, on), MaxDifference(lit1, lit2), builds,
    scene.Mapper->GetNumberOfShaderBuilds(), uploads, scene.Mapper->GetNumberOfVolumeUploads());
  ETF_CHECK(MaxDifference(lit1, lit2) > 0.05);
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds);
  ETF_CHECK(scene.Mapper->GetNumberOfVolumeUploads() == uploads);
  // The number of lights is compile-time: a second light rebuilds once.
  vtkNew<vtkLight> second;
  second->SetLightTypeToHeadlight();
  scene.Renderer->AddLight(second);
  scene.Render();
  scene.Render();
  std::printf("a second light: builds %d -> %d\n", builds, scene.Mapper->GetNumberOfShaderBuilds());
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1);
  scene.Renderer->RemoveLight(second);
  scene.Render();

  // Pure ambient 1 is the unshaded image. A material change is a volume
  // property change: the superclass rebuilds once, as for any.
  builds = scene.Mapper->GetNumberOfShaderBuilds();
  scene.Property->SetAmbient(1.0);
  scene.Property->SetDiffuse(0.0);
  scene.Property->SetSpecular(0.0);
  const std::vector<float> ambientOnly = scene.Render();
  std::printf("ka = 1, kd = ks = 0: max difference to ShadeOff %.2e; builds %d -> %d\n",
    MaxDifference(ambientOnly, off), builds, scene.Mapper->GetNumberOfShaderBuilds());
  ETF_CHECK(MaxDifference(ambientOnly, off) == 0.0);
  ETF_CHECK(scene.Mapper->GetNumberOfShaderBuilds() == builds + 1);
}

// A weak gradient inside the fallback band: a ramp of 6 per voxel over the
// whole volume (range 0..186: |g| = 3.2% of range / spacing, between the band's
// 1% and 4%) is shaded with weight w = smoothstep(1%, 4%, |g|): the pixel is
// A mix(c, shaded, w).
void TestWeakGradient()
{
  const Material m;
  auto image = MakeRamp(1, false, 6.0, 0.0, 186.0);
  Scene scene(image, 0.5);
  SetUp(scene, m, false, 93.0, 6.0);
  const std::vector<float> off = scene.Render();
  scene.Property->ShadeOn();
  const std::vector<float> on = scene.Render();
  const double angle = vtkMath::RadiansFromDegrees(30.0);
  double n[3] = { -std::cos(angle), 0.0, std::sin(angle) };
  double lit[3], blended[3];
  Predict(scene.Renderer, m, n, true, lit);
  const double t = (6.0 / 186.0 - 0.01) / (0.04 - 0.01);
  const double w = t * t * (3.0 - 2.0 * t);
  for (int c = 0; c < 3; ++c)
  {
    blended[c] = Color[c] + w * (lit[c] - Color[c]);
  }
  const Agreement a = Compare(off, on, blended);
  std::printf("weak gradient (3.2%% of range / spacing): weight %.4f, colour (%.4f %.4f %.4f); %d "
              "pixels, max |on - A mix| %.4f <= %.4f\n",
    w, blended[0], blended[1], blended[2], a.Pixels, a.Maximum, Tolerance);
  ETF_CHECK(a.Pixels > 1000 && a.Maximum <= Tolerance && a.AlphaChange <= 1.0 / 255.0);
}

// A homogeneous volume: gradient 0 everywhere, so the shaded image is the unshaded one.
void TestHomogeneous()
{
  auto image = etf_test::MakeVolume([](int, int, int) { return 200; });
  Scene scene(image, 0.5);
  const double center[2] = { 200.0, 0.0 }, covariance[3] = { 100.0, 0.0, 100.0 };
  scene.Functions->AddFunction(center, covariance, 0.05, Color);
  const std::vector<float> off = scene.Render();
  scene.Property->ShadeOn();
  const std::vector<float> on = scene.Render();
  const int p = etf_test::PixelAt(15.5, 15.5);
  std::printf("homogeneous volume: alpha %.3f, shaded vs unshaded max difference %.2e\n",
    off[p + 3], MaxDifference(off, on));
  ETF_CHECK(off[p + 3] > 0.3);
  ETF_CHECK(MaxDifference(off, on) == 0.0);
  ETF_CHECK(etf_test::AllFinite(on));
}

// Seven lights: the first six are used, reported once; a positional light, once.
void TestLightLimits()
{
  auto image = MakeRamp(1);
  Scene scene(image, 0.5);
  SetUp(scene, Material());
  scene.Property->ShadeOn();
  vtkNew<etf_test::MessageObserver> messages;
  messages->Observe(scene.Mapper);
  scene.Renderer->RemoveAllLights();
  for (int i = 0; i < 7; ++i)
  {
    scene.Renderer->AddLight(SceneLight(-1.0, 1.0, 0.1));
  }
  scene.Render();
  std::printf("7 lights: %d used, %d warning(s): %s", scene.Mapper->GetNumberOfShadingLights(),
    messages->GetWarnings(), etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(scene.Mapper->GetNumberOfShadingLights() == 6);
  ETF_CHECK(messages->GetWarnings() == 1 && messages->LastContains("beyond the first 6"));
  scene.Render();
  ETF_CHECK(messages->GetWarnings() == 1);
  scene.Renderer->RemoveAllLights();
  auto spot = SceneLight(-1.0, 1.0, 1.0);
  spot->PositionalOn();
  scene.Renderer->AddLight(spot);
  scene.Render();
  scene.Render();
  std::printf("positional light: %d warning(s): %s", messages->GetWarnings() - 1,
    etf_test::MessageText(messages->GetLast()).c_str());
  ETF_CHECK(messages->GetWarnings() == 2 && messages->LastContains("positional"));
  ETF_CHECK(scene.Mapper->GetNumberOfShadingLights() == 1);
}
} // namespace

int main()
{
  TestClosedForm(false);
  TestClosedForm(true);
  TestToggleAndEdits();
  TestWeakGradient();
  TestHomogeneous();
  TestLightLimits();
  return ETF_TEST_RESULT();
}
