// Gradient shading of the ETF colour (ETF_SHADE: the volume property's
// ShadeOn). Prepended by the mapper: ETF_MAX_LIGHTS (the uniform arrays'
// size) and ETF_LIGHT_COUNT (the lights shaded with: a compile-time constant,
// so every light loop is unrolled with constant array indices; dynamically
// indexed arrays and masked if-bodies are what costs on llvmpipe). The
// uniforms are the mapper's custom uniforms, set on every render (a light's
// direction or colour, the camera or the volume matrix change no code):
//   etf_normalRows[3]    rows of (W D)^-T: the shader's gradient (grid axes,
//                        data units per world unit) to world space, W the
//                        volume's matrix, D the image's direction matrix
//   etf_worldRows[3]     rows of W: a dataset direction to world space
//   etf_lightDirection[] world unit vectors towards each light (position - focal point)
//   etf_lightDiffuse[], etf_lightSpecular[]  the light's colours times its intensity
//   etf_material         (ambient, diffuse, specular, specular power) of component 0
//   etf_shadeBand        gradient magnitudes (lo, hi): unshaded below lo, fully
//                        shaded above hi, smoothstep between
//   etf_twoSidedLighting the renderer's TwoSidedLighting
// The normal is n = -grad / |grad| (it points from high to low values), turned
// towards the viewer when two-sided lighting is on. Shaded colour, clamped to [0, 1]:
//   c (ka + kd sum_k Ld_k max(0, n.l_k)) + ks sum_k [n.l_k > 0] Ls_k max(0, n.h_k)^p
// with h_k = normalize(l_k + v) per ray, v the unit vector towards the eye.

vec3 etf_viewDirection; // per ray, world, towards the eye
#if ETF_LIGHT_COUNT > 0
vec3 etf_halfway[ETF_LIGHT_COUNT]; // per ray, world, (l_k + v) normalised
#endif

vec3 etf_rowsTimes(vec3 r0, vec3 r1, vec3 r2, vec3 x)
{
  return vec3(dot(r0, x), dot(r1, x), dot(r2, x));
}

// Per ray: the view vector from the ray direction (dataset space, as
// computeRayDirection() gives it) and the halfway vectors.
void etf_initLighting(vec3 rayDirection)
{
  vec3 v = -etf_rowsTimes(etf_worldRows[0], etf_worldRows[1], etf_worldRows[2], rayDirection);
  float vv = dot(v, v);
  etf_viewDirection = vv > 0.0 ? v * inversesqrt(vv) : vec3(0.0, 0.0, 1.0);
#if ETF_LIGHT_COUNT > 0
  for (int k = 0; k < ETF_LIGHT_COUNT; ++k)
  {
    vec3 s = etf_lightDirection[k] + etf_viewDirection;
    float ss = dot(s, s);
    // A light straight behind the surface seen (l = -v) has no halfway vector.
    etf_halfway[k] = ss > 1e-12 ? s * inversesqrt(ss) : vec3(0.0);
  }
#endif
}

// The shaded colour of an ETF colour for a gradient (grid axes). Branch-free
// (selects): a gradient below etf_shadeBand.x, non-finite, or of a homogeneous
// region (0) gives weight 0 and the colour itself is selected, so the NaN of
// a normal that cannot be formed never reaches the result.
vec3 etf_shade(vec3 color, vec3 gradient)
{
  vec3 g = etf_rowsTimes(etf_normalRows[0], etf_normalRows[1], etf_normalRows[2], gradient);
  float lengthSquared = dot(g, g);
  float inverseLength = inversesqrt(max(lengthSquared, 1e-36));
  float len = lengthSquared * inverseLength; // NaN for an infinite gradient
  float weight = (len > etf_shadeBand.x && len < 1e30) ?
    smoothstep(etf_shadeBand.x, etf_shadeBand.y, len) : 0.0;
  vec3 n = -g * inverseLength;
  n = (etf_twoSidedLighting != 0 && dot(n, etf_viewDirection) < 0.0) ? -n : n;
  vec3 diffuseLight = vec3(0.0);
  vec3 specularLight = vec3(0.0);
#if ETF_LIGHT_COUNT > 0
  for (int k = 0; k < ETF_LIGHT_COUNT; ++k)
  {
    float nl = dot(n, etf_lightDirection[k]);
    float nh = dot(n, etf_halfway[k]);
    diffuseLight += max(nl, 0.0) * etf_lightDiffuse[k];
    specularLight += (nl > 0.0 && nh > 0.0 ? pow(nh, etf_material.w) : 0.0) *
      etf_lightSpecular[k];
  }
#endif
  vec3 lit = clamp(color * (etf_material.x + etf_material.y * diffuseLight) +
      etf_material.z * specularLight, 0.0, 1.0);
  return weight > 0.0 ? mix(color, lit, weight) : color;
}
