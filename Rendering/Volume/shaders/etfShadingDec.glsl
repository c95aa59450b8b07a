// Classification and compositing with ellipsoidal Gaussian transfer functions.
// Prepended by the mapper: ETF_MODE (0 analytic, 1 numerical table, 2 point
// sampled, 3 adaptive: closed form for segments of whitened length at least
// ETF_ADAPTIVE_LENGTH, midpoint evaluation below), ETF_TWO_FIELDS (features = two components instead of value and
// gradient magnitude), ETF_UPLOADED_GRADIENT (value and gradient magnitude
// read as components 0 and 1 of the mapper's (value, voxel |grad|) texture:
// one fetch a sample; the shading gradient is computed only for the
// contributions shaded), ETF_SHADE (gradient shading of the colour: the
// functions of etfLighting.glsl), ETF_COMPONENT_0 / ETF_COMPONENT_1 (the
// texture components of the two axes), ETF_SKIPPING (empty-space skipping over a block
// grid; the blocks' extinction bounds in the RG32F texture etf_blockExtinction), ETF_BLOCK_LISTS (with skipping: each block's list of the ETFs that can
// contribute there, a 64-bit mask in the RGBA8 texture etf_blockMasks, and
// only those are evaluated), ETF_MAX_FUNCTIONS, ETF_ERF_TABLE_SIZE, ETF_ERF_TABLE_RANGE, and the
// functions of etfSegmentIntegral.glsl. The uniforms etf_* are the mapper's
// custom uniforms (VTK declares them with the other custom uniforms): changing
// them needs no shader rebuild. ETF j is etf_functions[3j .. 3j+2]:
// (centre.xy, tau, log tau), the whitening W row-major, (colour.rgb, 0).

vec3 etf_textureSize;    // texels per axis
vec3 etf_rayStart;       // the first sample's position (texture coordinates)
float etf_rayStartT;     // g_currentT at the first sample
vec3 etf_voxelStep;      // one voxel in texture coordinates
vec2 etf_previousFeature;
vec3 etf_previousGradient; // gradient at the previous sample (the shading normal's source)
#if defined(ETF_UPLOADED_GRADIENT) && defined(ETF_SHADE)
// The features carry no gradient: the shading normal's gradient is computed
// from these positions (texture coordinates) when a contribution is shaded.
#define ETF_DEFERRED_NORMAL
vec3 etf_samplePosition;
vec3 etf_previousPosition;
#endif
#ifdef ETF_SHADE
// What is left of the ray's share of contributions composited unshaded.
#define ETF_UNSHADED_BUDGET (1.0 / 512.0)
float etf_unshadedBudget;
#endif
bool etf_hasPrevious;
float etf_segmentLength; // world length of one ray step
float etf_logSegmentLength;
#ifdef ETF_SKIPPING
float etf_blockStepsLeft; // whole steps left inside the current active block
// Optical depth a ray may skip: GetSkippingOpticalDepthBound(). Removing
// optical depth delta from a ray changes its pixel by at most delta per
// channel (a removed contribution of opacity a = 1 - exp(-d) changes the
// composite by a (c - C_behind), |c - C_behind| <= 1, and a <= d), so the
// image with skipping is within 1/256 of the one without.
#define ETF_SKIPPING_BUDGET (1.0 / 256.0)
float etf_skippedDepth; // the bound of the optical depth this ray has skipped so far
bool etf_chainSegments; // steps of at most one voxel per axis: segments may be leapt block after block
bool etf_pendingLeap;   // the last iteration leapt: look at the next block first
#endif
#ifdef ETF_BLOCK_LISTS
uvec2 etf_blockList; // the ETFs of the current active block (bit j: ETF 32 w + j in word w)
uvec2 etf_allList;   // every drawn ETF: for samples and segments outside a cached block
#endif


// Steps (fractional) from p along g_dirStep to the exit of the texture box
// [in_texMin, in_texMax]; 1e30 for a zero direction.
float etf_stepsToBoxExit(vec3 p)
{
  float steps = 1e30;
  for (int i = 0; i < 3; ++i)
  {
    if (g_dirStep[i] > 0.0)
    {
      steps = min(steps, (in_texMax[0][i] - p[i]) / g_dirStep[i]);
    }
    else if (g_dirStep[i] < 0.0)
    {
      steps = min(steps, (in_texMin[0][i] - p[i]) / g_dirStep[i]);
    }
  }
  return steps;
}

// Texel to data units with VTK's own uniforms: in_volume_scale/bias map a
// texel to [0, 1] over in_scalarsRange, the finite range VTK computed. VTK's
// normalisation takes an n-bit integer texel as v / 2^n where GL's unorm
// (snorm) formats store v / (2^n - 1) (v / (2^(n-1) - 1)): etf_texelCorrection
// is that ratio, (2^n - 1) / 2^n, and 1 for float textures (float data, and the
// types VTK converts to float itself). A constant component (VTK gives it a
// 1e-6 wide range) is its value; non-finite texels stay non-finite.
float etf_toData(float texel, int c)
{
  vec2 range = in_scalarsRange[c];
  float s = texel * in_volume_scale[0][c] + in_volume_bias[0][c];
  float constant = (isnan(texel) || isinf(texel)) ? texel : range.x;
  return range.y > range.x ? mix(range.x, range.y, s) * etf_texelCorrection : constant;
}

// Data units per texel unit of component c (0 for a constant component).
float etf_dataPerTexel(int c)
{
  vec2 range = in_scalarsRange[c];
  return in_volume_scale[0][c] * (range.y - range.x) * etf_texelCorrection;
}

// False for features read from a non-finite voxel (NaN or Inf anywhere in the
// value's or the gradient's texel footprint): such a sample is transparent.
bool etf_isFinite(vec2 f)
{
  return !(any(isnan(f)) || any(isinf(f)));
}

// Gradient of component ETF_COMPONENT_0 at p (texture coordinates): central
// differences one voxel away along each axis, positions clamped to the
// voxel-centre box, divided by 2 spacing (data units per world unit, grid axes).
vec3 etf_gradient(vec3 p)
{
  vec3 lo = in_texMin[0];
  vec3 hi = in_texMax[0];
  vec3 ex = vec3(etf_voxelStep.x, 0.0, 0.0);
  vec3 ey = vec3(0.0, etf_voxelStep.y, 0.0);
  vec3 ez = vec3(0.0, 0.0, etf_voxelStep.z);
  vec3 difference;
  difference.x = texture3D(in_volume[0], clamp(p + ex, lo, hi))[ETF_COMPONENT_0] -
    texture3D(in_volume[0], clamp(p - ex, lo, hi))[ETF_COMPONENT_0];
  difference.y = texture3D(in_volume[0], clamp(p + ey, lo, hi))[ETF_COMPONENT_0] -
    texture3D(in_volume[0], clamp(p - ey, lo, hi))[ETF_COMPONENT_0];
  difference.z = texture3D(in_volume[0], clamp(p + ez, lo, hi))[ETF_COMPONENT_0] -
    texture3D(in_volume[0], clamp(p - ez, lo, hi))[ETF_COMPONENT_0];
  return difference * etf_dataPerTexel(ETF_COMPONENT_0) / (2.0 * in_cellSpacing[0]);
}

// Feature vector at p (texture coordinates): (value, |gradient|) with the
// gradient of etf_gradient(); or (component ETF_COMPONENT_0, component
// ETF_COMPONENT_1) in two-field mode, with no gradient fetch unless shaded
// (ETF_SHADE: the gradient of ETF_COMPONENT_0, six more fetches), or
// (value, uploaded |grad|) with ETF_UPLOADED_GRADIENT (no gradient). gradient
// receives the gradient (zero in two-field mode without shading): the
// shading normal comes from it, at no extra fetch in value/gradient mode.
vec2 etf_features(vec3 p, out vec3 gradient)
{
#if defined(ETF_TWO_FIELDS) || defined(ETF_UPLOADED_GRADIENT)
  // ETF_UPLOADED_GRADIENT: components 0 and 1 (ETF_COMPONENT_0, _1) are the
  // value and the trilinear interpolation of the voxel gradient magnitudes.
  vec4 t = texture3D(in_volume[0], p);
#if defined(ETF_SHADE) && !defined(ETF_UPLOADED_GRADIENT)
  gradient = etf_gradient(p);
#else
  gradient = vec3(0.0);
#endif
  return vec2(etf_toData(t[ETF_COMPONENT_0], ETF_COMPONENT_0),
    etf_toData(t[ETF_COMPONENT_1], ETF_COMPONENT_1));
#else
  gradient = etf_gradient(p);
  float value = etf_toData(texture3D(in_volume[0], p)[ETF_COMPONENT_0], ETF_COMPONENT_0);
  return vec2(value, length(gradient));
#endif
}

// Whitened coordinates z = W (x - mu), W row-major in a vec4.
vec2 etf_whiten(int j, vec2 x)
{
  vec2 dx = x - etf_functions[3 * j].xy;
  vec4 w = etf_functions[3 * j + 1];
  return vec2(w.x * dx.x + w.y * dx.y, w.z * dx.x + w.w * dx.y);
}

#if ETF_MODE == 1
// Entry i of the table, packed four to a vec4 (tight in every GL's uniform storage).
float etf_erfTableAt(int i)
{
  return etf_erfTable[i / 4][i - 4 * (i / 4)];
}

// erf from a table of ETF_ERF_TABLE_SIZE samples over
// [-ETF_ERF_TABLE_RANGE, ETF_ERF_TABLE_RANGE], linear interpolation, clamped.
float etf_erfTableLookup(float x)
{
  float last = float(ETF_ERF_TABLE_SIZE - 1);
  float f = clamp((x + ETF_ERF_TABLE_RANGE) / (2.0 * ETF_ERF_TABLE_RANGE) * last, 0.0, last);
  int i = int(min(floor(f), last - 1.0));
  float w = f - float(i);
  return mix(etf_erfTableAt(i), etf_erfTableAt(i + 1), w);
}

float etf_unitSegmentIntegralTable(vec2 a, vec2 b)
{
  vec2 d = b - a;
  float len2 = dot(d, d);
  float shortLength = etf_shortSegmentLength();
  if (len2 < shortLength * shortLength)
  {
    return etf_shortSegmentIntegral(a.x, a.y, b.x, b.y);
  }
  float len = sqrt(len2);
  float u0 = dot(a, d) / (len * 1.41421356237);
  float u1 = u0 + len / 1.41421356237;
  float cross = a.x * d.y - a.y * d.x;
  float closest = cross * cross / len2;
  float value = 1.25331413732 / len * exp(-0.5 * closest) *
    (etf_erfTableLookup(u1) - etf_erfTableLookup(u0));
  return max(value, 0.0);
}
#endif

#ifdef ETF_BLOCK_LISTS
// The ETF loop over a list. The index j stays the same on every SIMD lane
// (llvmpipe then reads etf_functions[3j] once per lane group; a per-lane j,
// e.g. from iterating each lane's set bits, makes every uniform read a
// gather, measured 0.74-0.88x as fast as no lists). An ETF's body runs
// in a loop entered at most once: llvmpipe skips a loop no lane enters (an
// if-body would run masked), so an ETF that no lane's list holds costs the
// bit test only.
#define ETF_FOR_EACH_LISTED(statement) \
  for (int etf_j = 0; etf_j < ETF_MAX_FUNCTIONS; ++etf_j) \
  { \
    if (etf_j >= etf_count) \
    { \
      break; \
    } \
    bool etf_listed = ((list[etf_j / 32] >> uint(etf_j - 32 * (etf_j / 32))) & 1u) != 0u; \
    while (etf_listed) \
    { \
      statement; \
      etf_listed = false; \
    } \
  }

// Word w of block b's list: texel (2 b.x + w, b.y, b.z) of etf_blockMasks,
// least significant byte in red.
uvec2 etf_readBlockList(ivec3 b)
{
  uvec4 lo = uvec4(texelFetch(etf_blockMasks, ivec3(2 * b.x, b.y, b.z), 0) * 255.0 + 0.5);
  uvec4 hi = uvec4(texelFetch(etf_blockMasks, ivec3(2 * b.x + 1, b.y, b.z), 0) * 255.0 + 0.5);
  return uvec2(lo.r | (lo.g << 8) | (lo.b << 16) | (lo.a << 24),
    hi.r | (hi.g << 8) | (hi.b << 16) | (hi.a << 24));
}
#endif

// Composite an emission-absorption contribution: optical depth and the
// depth-weighted colour sum; never lets NaN or Inf reach g_fragColor. With
// ETF_SHADE the colour (not the opacity) is shaded with the gradient.
void etf_composite(float opticalDepth, vec3 weightedColor, vec3 gradient)
{
  if (!(opticalDepth > 0.0) || opticalDepth > 1e30)
  {
    return;
  }
  float alpha = 1.0 - exp(-opticalDepth);
  vec3 color = clamp(weightedColor / opticalDepth, 0.0, 1.0);
  float remaining = 1.0 - g_fragColor.a;
#ifdef ETF_SHADE
  // A contribution whose share of the pixel (remaining * alpha) fits in the
  // ray's unshaded budget keeps its unshaded colour and spends the budget:
  // the pixel's colour is then off by less than ETF_UNSHADED_BUDGET in total
  // (colours lie in [0, 1]), and the Gaussian tails' faint samples, most of
  // the samples in the active blocks, are not shaded. llvmpipe runs an if's
  // body masked for every SIMD lane group but skips a loop that no lane
  // enters: the shading sits in a loop run at most once.
  float etf_share = remaining * alpha;
  bool etf_unshaded = etf_share <= etf_unshadedBudget;
  etf_unshadedBudget -= etf_unshaded ? etf_share : 0.0;
  float etf_toShade = etf_unshaded ? 0.0 : 1.0;
  while (etf_toShade > 0.0)
  {
#ifdef ETF_DEFERRED_NORMAL
    // Uploaded |grad|: the gradient for the normal only here, for the
    // contributions shaded (the segment's two ends, as ON_THE_FLY averages them).
#if ETF_MODE == 2
    gradient = etf_gradient(etf_samplePosition);
#else
    gradient = 0.5 * (etf_gradient(etf_previousPosition) + etf_gradient(etf_samplePosition));
#endif
#endif
    color = etf_shade(color, gradient);
    etf_toShade = 0.0;
  }
#endif
  g_fragColor.rgb += remaining * alpha * color;
  g_fragColor.a += remaining * alpha;
}

#if ETF_MODE == 2
// ETF j's term of a point sample at x.
void etf_addSampleTerm(int j, vec2 x, inout float depth, inout vec3 weighted)
{
  vec2 z = etf_whiten(j, x);
  float r = etf_functions[3 * j].z * etf_segmentLength * exp(-0.5 * dot(z, z));
  depth += r;
  weighted += r * etf_functions[3 * j + 2].rgb;
}

// Post-classification at one sample: opacity 1 - exp(-D sum_j tau_j g_j(x)),
// colour shaded with the sample's gradient; with ETF_BLOCK_LISTS only the ETFs
// of list.
#ifdef ETF_BLOCK_LISTS
void etf_compositeSample(vec2 x, vec3 gradient, uvec2 list)
#else
void etf_compositeSample(vec2 x, vec3 gradient)
#endif
{
  float depth = 0.0;
  vec3 weighted = vec3(0.0);
#ifdef ETF_BLOCK_LISTS
  ETF_FOR_EACH_LISTED(etf_addSampleTerm(etf_j, x, depth, weighted))
#else
  for (int j = 0; j < ETF_MAX_FUNCTIONS; ++j)
  {
    if (j >= etf_count)
    {
      break;
    }
    etf_addSampleTerm(j, x, depth, weighted);
  }
#endif
  etf_composite(depth, weighted, gradient);
}
#else
// ETF j's term of the pre-integrated segment from features f (front) to b
// (back), taken as linear: R_j = tau_j D UnitSegmentIntegral(W_j (f - mu_j),
// W_j (b - mu_j)). An ETF whose closest approach keeps tau_j D exp(-C/2)
// below 2^-24 is culled.
void etf_addSegmentTerm(int j, vec2 f, vec2 b, inout float depth, inout vec3 weighted)
{
  vec2 za = etf_whiten(j, f);
  vec2 zb = etf_whiten(j, b);
#if ETF_MODE == 3
  // ADAPTIVE: the closed form only where the ETF is narrow against the
  // feature change across the segment (whitened length L at least
  // ETF_ADAPTIVE_LENGTH) and the segment comes near enough to the ETF's
  // centre to matter (the culling test below, with the lower bound
  // (|m| - L/2)^2 of |z|^2 on the segment, m its midpoint: no division);
  // else one evaluation at the midpoint, within L^2 exp(-C/2) / 24 of the
  // closed form. The closed form sits in a loop run at most once: llvmpipe
  // skips a loop no SIMD lane enters, where it would run an if-body masked.
  vec2 dz = zb - za;
  float len2 = dot(dz, dz);
  vec2 zm = 0.5 * (za + zb);
  float unitIntegral = exp(-0.5 * dot(zm, zm)); // etf_unitSegmentIntegralMidpoint
  float etf_nearest = max(length(zm) - 0.5 * sqrt(len2), 0.0);
  bool etf_closedForm = len2 >= ETF_ADAPTIVE_LENGTH * ETF_ADAPTIVE_LENGTH &&
    0.5 * etf_nearest * etf_nearest <= etf_functions[3 * j].w + etf_logSegmentLength + 16.6355;
  while (etf_closedForm)
  {
    unitIntegral = etf_unitSegmentIntegralLong(za.x, za.y, zb.x, zb.y);
    etf_closedForm = false;
  }
#else
  float closest = etf_closestApproachSquared(za.x, za.y, zb.x, zb.y);
  if (0.5 * closest > etf_functions[3 * j].w + etf_logSegmentLength + 16.6355)
  {
    return;
  }
#if ETF_MODE == 1
  float unitIntegral = etf_unitSegmentIntegralTable(za, zb);
#else
  float unitIntegral = etf_unitSegmentIntegralAnalytic(za.x, za.y, zb.x, zb.y);
#endif
#endif
  float r = etf_functions[3 * j].z * etf_segmentLength * unitIntegral;
  depth += r;
  weighted += r * etf_functions[3 * j + 2].rgb;
}

// The segment from f to b over every drawn ETF (with ETF_BLOCK_LISTS: over
// the ETFs of list), composited; the colour is shaded with gradient (the mean
// of the endpoints' gradients).
#ifdef ETF_BLOCK_LISTS
void etf_compositeSegment(vec2 f, vec2 b, vec3 gradient, uvec2 list)
#else
void etf_compositeSegment(vec2 f, vec2 b, vec3 gradient)
#endif
{
  float depth = 0.0;
  vec3 weighted = vec3(0.0);
#ifdef ETF_BLOCK_LISTS
  ETF_FOR_EACH_LISTED(etf_addSegmentTerm(etf_j, f, b, depth, weighted))
#else
  for (int j = 0; j < ETF_MAX_FUNCTIONS; ++j)
  {
    if (j >= etf_count)
    {
      break;
    }
    etf_addSegmentTerm(j, f, b, depth, weighted);
  }
#endif
  etf_composite(depth, weighted, gradient);
}
#endif

#ifdef ETF_SKIPPING
// Empty-space skipping. The block grid covers voxel coordinates
// v = p * textureSize - 0.5 in blocks of etf_blockSize voxels; texel b of
// etf_blockExtinction holds block b's extinction bound kappa_b (per world
// unit, every drawn ETF) and, with ETF_BLOCK_LISTS, the part of it its list
// drops.
ivec3 etf_blockOf(vec3 p)
{
  vec3 v = p * etf_textureSize - 0.5;
  vec3 b = clamp(floor(v / etf_blockSize), vec3(0.0), etf_blockCount - 1.0);
  return ivec3(b);
}

vec2 etf_readBlockExtinction(ivec3 b)
{
  return texelFetch(etf_blockExtinction, b, 0).rg;
}

// Whole ray steps that keep p inside block b (0 if none): moving by them
// keeps the sample phase, so the image with skipping matches the one without.
float etf_stepsInsideBlock(vec3 p, ivec3 b)
{
  vec3 lo = (vec3(b) * etf_blockSize + 0.5) / etf_textureSize;
  vec3 hi = ((vec3(b) + 1.0) * etf_blockSize + 0.5) / etf_textureSize;
  lo = max(lo, in_texMin[0]);
  hi = min(hi, in_texMax[0]);
  float steps = 1e30;
  for (int i = 0; i < 3; ++i)
  {
    if (g_dirStep[i] > 0.0)
    {
      steps = min(steps, (hi[i] - p[i]) / g_dirStep[i]);
    }
    else if (g_dirStep[i] < 0.0)
    {
      steps = min(steps, (lo[i] - p[i]) / g_dirStep[i]);
    }
  }
  return max(floor(steps), 0.0);
}
#endif
