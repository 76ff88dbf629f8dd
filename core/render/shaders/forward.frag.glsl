#version 450 core
// Forward fragment stage: L = E + (1 - r) * A * D + r * tint * A * R (core/SHADING.md), the
// executable form of that text: change both together. Every feature is a compile-time variant
// (ForwardVariant in core/render/passes/forward_pass.h), so a fragment pays only for what its
// object uses: software rasterizers run both sides of a branch on a uniform.
//
// Variant macros (0 or absent = off):
//   LOOKUP           where R comes from: 0 none (R = 0), 1 texel for pixel, 2 scaled, 3 cube
//                    map, 4 dual-paraboloid map, 5 view-dependent sphere map (perspective),
//                    6 view-dependent sphere map (ball, core/render/curved/ball_map.h), 7 traced
//                    (trace.glsl: the mirror ray through the scene's BVH; needs DIFFUSE)
//   ENV_CORRECTION   LOOKUP 3 and 4: 0 the mirror direction, 1 distance impostor, 2 proxy box
//   BASE_COLOR_TEXTURE, EMISSIVE_TEXTURE, VERTEX_COLOR   the material's inputs
//   UNLIT            KHR_materials_unlit: A only
//   DIFFUSE          r < 1: the (1 - r) A D term (ambient)
//   LIGHTS           DIFFUSE with lights: D sums them
//   LIGHT_COUNT, LIGHT_KINDS   LIGHTS, for at most 8 lights: their number and a list of their
//                    kinds as constants (0 directional, 1 point, 2 spot; + 3 with a range), so
//                    the loop unrolls and each light's branches compile away; without them
//                    the lights come from a storage buffer and their kinds from its data
//   DISTANCE_OUTPUT  alpha = radius / |x - eye| (faces of distance impostors; a planar mirror
//                    that mostly reflects writes its reflection map's alpha instead)
//   COMPOSE          the stencil reflections' variant: base shading, and r * tint * A as the
//                    second dual-source output
// PARABOLOID_BORDER (always defined): texels between a paraboloid half's rim and its edge.
//
// Sections: inputs · lights · environment lookups · reflection lookups · main.
#ifndef LOOKUP
#define LOOKUP 0
#endif
#ifndef ENV_CORRECTION
#define ENV_CORRECTION 0
#endif

const float PI = 3.14159265358979;

// ---- Inputs ---------------------------------------------------------------------------------
uniform vec3 uEye;
uniform vec4 uBaseColorFactor;
uniform vec3 uEmissive;       // emissiveFactor * emissiveStrength
uniform bool uDoubleSided;
uniform float uReflectivity;  // r = Object::reflectivity
uniform vec3 uTint;           // Object::tint

#if BASE_COLOR_TEXTURE
uniform int uBaseColorTexCoord;
uniform mat3 uBaseColorUvTransform;
layout(binding = 0) uniform sampler2D uBaseColorTexture;
#endif
#if EMISSIVE_TEXTURE
uniform int uEmissiveTexCoord;
uniform mat3 uEmissiveUvTransform;
layout(binding = 1) uniform sampler2D uEmissiveTexture;
#endif

in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vUv0;
in vec2 vUv1;
in vec4 vColor;
#if COMPOSE
layout(location = 0, index = 0) out vec4 outColor;
layout(location = 0, index = 1) out vec4 outFactor;
#else
layout(location = 0) out vec4 outColor;
#endif

vec2 textureUv(int texCoord, mat3 transform) {
  vec2 uv = texCoord == 1 ? vUv1 : vUv0;
  return (transform * vec3(uv, 1.0)).xy;
}

// ---- Lights ---------------------------------------------------------------------------------
#if DIFFUSE
uniform vec3 uAmbient;
#if LIGHTS
// One light (GpuLight, core/render/passes/gpu_scene.h): position xyz world, w 0 directional, 1
// point, 2 spot; direction xyz unit travel direction, w range (0 = infinite); radiance rgb colour *
// intensity; cone x cos(outer), y max(1e-4, cos(inner) - cos(outer)).
#ifdef LIGHT_KINDS
const int kLightKinds[LIGHT_COUNT] = int[](LIGHT_KINDS);
uniform vec4 uLightPosition[LIGHT_COUNT];
uniform vec4 uLightDirection[LIGHT_COUNT];
uniform vec4 uLightRadiance[LIGHT_COUNT];
uniform vec4 uLightCone[LIGHT_COUNT];
#else
struct GpuLight {
  vec4 position;
  vec4 direction;
  vec4 radiance;
  vec4 cone;
};
layout(std430, binding = 0) readonly buffer Lights { GpuLight lights[]; };
uniform int uLightCount;
#endif

// The cosine-weighted irradiance / pi of one light at x. kind >= 0: the light's kind as a
// constant (LIGHT_KINDS); -1: read from its data.
vec3 lightIrradiance(vec4 position, vec4 direction, vec4 radiance, vec4 cone, int kind, vec3 x,
                     vec3 n) {
  int type = kind >= 0 ? kind % 3 : int(position.w);
  bool ranged = kind >= 0 ? kind >= 3 : direction.w > 0.0;
  vec3 l;
  float att = 1.0;
  if (type == 0) {
    l = -direction.xyz;
  } else {
    vec3 toLight = position.xyz - x;
    float d2 = dot(toLight, toLight);
    if (d2 <= 0.0) return vec3(0.0);  // x at the light: no defined direction
    float dist = sqrt(d2);
    l = toLight / dist;
    att = 1.0 / max(d2, 1e-8);
    if (ranged) {
      float q = dist / direction.w;
      float window = clamp(1.0 - q * q * q * q, 0.0, 1.0);
      att *= window * window;
    }
    if (type == 2) {
      float t = clamp((dot(direction.xyz, -l) - cone.x) / cone.y, 0.0, 1.0);
      att *= t * t;
    }
  }
  return radiance.rgb * att * max(0.0, dot(n, l)) / PI;
}
#endif

// D: ambient plus the cosine-weighted irradiance / pi of every light (no shadows).
vec3 diffuseLighting(vec3 x, vec3 n) {
  vec3 d = uAmbient;
#if LIGHTS
#ifdef LIGHT_KINDS
  for (int i = 0; i < LIGHT_COUNT; ++i) {
    d += lightIrradiance(uLightPosition[i], uLightDirection[i], uLightRadiance[i], uLightCone[i],
                         kLightKinds[i], x, n);
  }
#else
  for (int i = 0; i < uLightCount; ++i) {
    d += lightIrradiance(lights[i].position, lights[i].direction, lights[i].radiance,
                         lights[i].cone, -1, x, n);
  }
#endif
#endif
  return d;
}
#endif

#if LOOKUP == 7
// The depth test before the shader: hidden fragments trace nothing, and the ray counters
// (storage-buffer writes, which would otherwise turn early tests off) count what is seen.
layout(early_fragment_tests) in;
#include "trace.glsl"
#endif

// ---- Distance output: the alpha of environment-map faces -----------------------------------
#if DISTANCE_OUTPUT
// xyz: the pass's eye; w: the radius. alpha = w / |x - xyz|, the relative inverse distance
// that distance impostors store (0 = the background, infinitely far). The eye is the map's
// centre in a face's own view and the centre mirrored on the path in its mirrored views: a
// point y seen in a mirror appears from the centre at its mirror image M(y), and
// |M(y) - centre| = |y - mirrored centre|, the unfolded distance.
uniform vec4 uDistanceOutput;
// Clamped: fp16 maps, and nothing nearer than the faces' near plane at 1/100 radius is drawn.
float outputAlpha(vec3 x) {
  return min(uDistanceOutput.w / max(length(x - uDistanceOutput.xyz), 1e-30), 1e4);
}
#else
float outputAlpha(vec3 x) { return 1.0; }
#endif

#if LOOKUP == 1 || LOOKUP == 2
// A planar mirror in a face: where its reflection dominates its colour (the factor r * tint * A
// on R reaches this in some channel), the texel shows the mirrored scene, which lies where the
// reflection map's alpha says (unfolded); storing the mirror's own surface there would put its
// image on the glass. Fainter mirrors keep their surface: the search meets what is on them.
// Without DISTANCE_OUTPUT both are 1.
const float UNFOLD_REFLECTANCE = 0.5;
float mirrorAlpha(vec3 x, vec3 factor, float stored) {
#if DISTANCE_OUTPUT
  return max(factor.r, max(factor.g, factor.b)) >= UNFOLD_REFLECTANCE ? stored : outputAlpha(x);
#else
  return 1.0;
#endif
}
#endif

// ---- Environment lookups of curved reflectors (core/SHADING.md "Corrected environment
// lookups"). envFetch is the one place that reads the map for a direction from its centre.
#if LOOKUP == 3 || LOOKUP == 4
uniform vec4 uEnvCentre;  // xyz: the map's centre (world); w: its reflector's bounding radius
uniform float uEnvLod;    // glossy reflectors: the mip level of the final fetch; 0 = sharp

#if LOOKUP == 3
layout(binding = 3) uniform samplerCube uReflectionCube;
// The map's texel for a direction from its centre: rgb radiance, a = radius / distance.
vec4 envFetchLod(vec3 dirFromCentre, float lod) {
  return textureLod(uReflectionCube, dirFromCentre, lod);
}
// The 2x2 texels that bilinear filtering reads for a direction: one channel each (comp must be
// a constant), in textureGather's order.
#define ENV_GATHER(dirFromCentre, comp) textureGather(uReflectionCube, dirFromCentre, comp)
// The same map read by its nearest texel (ForwardPass binds it with a nearest sampler): one texel
// a fetch instead of four, for the distance search's linear steps, which need only the gap's sign.
layout(binding = 7) uniform samplerCube uReflectionCubeNearest;
float envNearestAlpha(vec3 dirFromCentre) {
  return textureLod(uReflectionCubeNearest, dirFromCentre, 0.0).a;
}
#else
// Both halves of the dual-paraboloid map (core/render/curved/paraboloid.h) side by side, 2N x N.
layout(binding = 4) uniform sampler2D uReflectionParaboloid;
// The half by the sign of y, uv = (x, z) / (1 + y) or (x, -z) / (1 - y), scaled into the
// half's oversized square (the rim lies PARABOLOID_BORDER texels inside its edge, so bilinear
// filtering at the rim never reads the other half).
vec2 paraboloidUv(vec3 dirFromCentre) {
  vec3 d = normalize(dirFromCentre);
  float size = float(textureSize(uReflectionParaboloid, 0).y);
  float inner = 1.0 - 2.0 * PARABOLOID_BORDER / size;  // 1 / s
  bool up = d.y >= 0.0;
  vec2 uv = up ? vec2(d.x, d.z) / (1.0 + d.y) : vec2(d.x, -d.z) / (1.0 - d.y);
  vec2 st = 0.5 + 0.5 * inner * uv;
  return vec2((st.x + (up ? 0.0 : 1.0)) * 0.5, st.y);
}
vec4 envFetchLod(vec3 dirFromCentre, float lod) {
  return textureLod(uReflectionParaboloid, paraboloidUv(dirFromCentre), lod);
}
#define ENV_GATHER(dirFromCentre, comp) \
  textureGather(uReflectionParaboloid, paraboloidUv(dirFromCentre), comp)
layout(binding = 7) uniform sampler2D uReflectionParaboloidNearest;  // as uReflectionCubeNearest
float envNearestAlpha(vec3 dirFromCentre) {
  return textureLod(uReflectionParaboloidNearest, paraboloidUv(dirFromCentre), 0.0).a;
}
#endif
vec4 envFetch(vec3 dirFromCentre) { return envFetchLod(dirFromCentre, 0.0); }

#if ENV_CORRECTION == 1
// Distance impostors (Szirmay-Kalos et al. 2005). The mirror ray is p(t) = xr + t r, xr the
// shaded point relative to the centre in units of the radius. Its points are parametrised by
// s in [0, 1] with t = L s / (1 - s), L = |xr|: then 1 / |p| falls linearly in s along a radial
// ray, so the gap g(s) = 1 / |p| - stored(p / |p|) is nearly linear and the secant converges
// fast. g > 0 in front of the stored surface, g < 0 behind it; s = 1 is the direction r at
// infinity, where g = -stored(r). Returns the direction from the centre to the hit (xyz) and
// the ray's inverse distance 1 / |p| there (w; -1 where the lookup is not a crossing).
const int ENV_LINEAR_STEPS = 12;
const int ENV_SECANT_STEPS = 8;
// The refinement stops where the gap (an inverse distance in radii) is this close to 0: a
// relative depth error of about 1e-4 at 2 radii, far under a texel's parallax.
const float ENV_CONVERGED = 5e-5;

// The stored inverse distance for a direction: the nearest texel's (the linear search) or the
// filtered one (the refinement).
float envStored(vec3 dirFromCentre, bool nearest) {
  return nearest ? envNearestAlpha(dirFromCentre) : envFetch(dirFromCentre).a;
}
// invDistance: 1 / |p(s)|, the ray's own inverse distance there (0 at infinity).
float envGap(vec3 xr, vec3 r, float l, float s, bool nearest, out vec3 dir,
             out float invDistance) {
  if (s >= 1.0) {
    dir = r;
    invDistance = 0.0;
    return -envStored(r, nearest);
  }
  vec3 p = xr + r * (l * s / (1.0 - s));
  float len = length(p);
  if (len < 1e-6) {  // through the centre: no direction of its own, and nothing is that close
    dir = r;
    invDistance = 1e6;
    return 1.0;
  }
  dir = p / len;
  invDistance = 1.0 / len;
  return invDistance - envStored(dir, nearest);
}

vec4 envCrossing(vec3 x, vec3 r) {
  float radius = max(uEnvCentre.w, 1e-30);
  vec3 xr = (x - uEnvCentre.xyz) / radius;
  float l = length(xr);
  if (!(l > 1e-4)) return vec4(r, -1.0);  // at the centre the map is exact
  vec3 dir0 = xr / l;
  float g0 = 1.0 / l - envFetch(dir0).a;
  if (!(g0 > 0.0)) return vec4(dir0, -1.0);  // x at or behind the stored surface: the hit is x
  // Linear search for the first sample behind the stored surface, by the nearest texels (the
  // refinement below reads filtered values; where the two disagree on the gap's sign, single
  // pixels bracket another crossing than filtered steps would)...
  float a = 0.0, ga = g0, b = 1.0, gb = 0.0;
  vec3 dir = r;
  float invDistance = 0.0;
  bool found = false;
  for (int i = 1; i <= ENV_LINEAR_STEPS && !found; ++i) {
    float s = float(i) / float(ENV_LINEAR_STEPS);
    float g = envGap(xr, r, l, s, true, dir, invDistance);
    if (g < 0.0) {
      b = s;
      gb = g;
      found = true;
    } else {
      a = s;
      ga = g;
    }
  }
  if (!found) return vec4(r, 0.0);  // nothing stored along the ray (the background): at infinity
  // ...then false position (Illinois) on the bracket a (in front) .. b (behind), until the gap
  // closes.
  int side = 0;
  for (int k = 0; k < ENV_SECANT_STEPS; ++k) {
    float s = (ga * b - gb * a) / (ga - gb);  // ga > 0 > gb: a finite point inside [a, b]
    float g = envGap(xr, r, l, s, false, dir, invDistance);
    if (abs(g) < ENV_CONVERGED) return vec4(dir, invDistance);
    if (g < 0.0) {
      b = s;
      gb = g;
      if (side == -1) ga *= 0.5;
      side = -1;
    } else {
      a = s;
      ga = g;
      if (side == 1) gb *= 0.5;
      side = 1;
    }
  }
  envGap(xr, r, l, (ga * b - gb * a) / (ga - gb), false, dir, invDistance);
  return vec4(dir, invDistance);
}

// Depth discontinuities of the map: where the 2x2 texels that filtering reads hold both a near
// and a far surface (inverse distances apart by more than ENV_EDGE_RATIO), filtered alpha ramps
// across one texel between them and the search lands on that ramp whenever the ray passes
// behind the near surface's silhouette as seen from the centre (the pedestal's rim under a
// ball: the ray goes on to the pedestal's side, which the centre never sees). Filtered colour
// there blends near and far by where in the texel the ray happened to cross: a ragged band
// along the texel grid. A crossing more than ENV_EDGE_BEHIND (relative distance) behind the
// near texels missed them: only the far texels are used; otherwise only the near ones.
const float ENV_EDGE_RATIO = 0.75;
const float ENV_EDGE_BEHIND = 0.02;

vec3 envCorrectedRadiance(vec3 x, vec3 r) {
  vec4 hit = envCrossing(x, r);
  if (hit.w < 0.0 || uEnvLod > 0.0) return envFetchLod(hit.xyz, uEnvLod).rgb;
  vec4 alpha = ENV_GATHER(hit.xyz, 3);
  float hi = max(max(alpha.x, alpha.y), max(alpha.z, alpha.w));
  float lo = min(min(alpha.x, alpha.y), min(alpha.z, alpha.w));
  if (!(lo < ENV_EDGE_RATIO * hi)) return envFetch(hit.xyz).rgb;
  float mid = 0.5 * (hi + lo);
  bool missedNear = hit.w < hi * (1.0 - ENV_EDGE_BEHIND);
  vec4 w = missedNear ? vec4(lessThan(alpha, vec4(mid))) : vec4(greaterThanEqual(alpha, vec4(mid)));
  vec3 sum = vec3(dot(ENV_GATHER(hit.xyz, 0), w), dot(ENV_GATHER(hit.xyz, 1), w),
                  dot(ENV_GATHER(hit.xyz, 2), w));
  return sum / dot(w, vec4(1.0));
}
#elif ENV_CORRECTION == 2
uniform vec3 uEnvBoxMin;  // the proxy box (world)
uniform vec3 uEnvBoxMax;
// Box projection: where the ray leaves the proxy box, seen from the centre. A ray that
// leaves it behind x (x outside the box, looking away) keeps its own direction.
vec3 envDirection(vec3 x, vec3 r) {
  float tExit = 3.4e38;
  for (int i = 0; i < 3; ++i) {
    if (abs(r[i]) < 1e-12) continue;  // parallel to this slab: it never leaves through it
    float t1 = (uEnvBoxMin[i] - x[i]) / r[i];
    float t2 = (uEnvBoxMax[i] - x[i]) / r[i];
    tExit = min(tExit, max(t1, t2));
  }
  if (!(tExit > 0.0) || tExit >= 3.4e38) return r;
  vec3 d = x + tExit * r - uEnvCentre.xyz;
  float len = length(d);
  return len > 1e-6 * max(uEnvCentre.w, 1e-30) ? d / len : r;
}
#else
vec3 envDirection(vec3 x, vec3 r) { return r; }  // the paper's lookup
#endif
#if ENV_CORRECTION != 1
vec3 envCorrectedRadiance(vec3 x, vec3 r) { return envFetchLod(envDirection(x, r), uEnvLod).rgb; }
#endif
#endif

// ---- Reflection lookups: R, the radiance arriving along the mirror direction from the
// reflection map of this recursion level -------------------------------------------------------
#if LOOKUP == 1 || LOOKUP == 2 || LOOKUP == 5 || LOOKUP == 6
layout(binding = 2) uniform sampler2D uReflectionMap;
#endif
#if LOOKUP == 2
// uv = gl_FragCoord.xy * uReflectionTexel + uReflectionOffset (a map smaller than the target,
// or an area-scaled reflection's part of its map).
uniform vec2 uReflectionTexel;
uniform vec2 uReflectionOffset;
#endif
#if LOOKUP == 5 || LOOKUP == 6
// The view-dependent sphere map, rendered from the reflector's centre towards the eye.
// LOOKUP 5, a wide perspective: the mirror direction's clip position under uSphereViewProj
// (projection * view), clamped to the map. LOOKUP 6, the ball: uSphereViewProj is the map's
// view rotation with its x and y rows scaled by BallProjection::scale.
uniform mat4 uSphereViewProj;
// The part of the map the sphere map was drawn into (xy, area-scaled maps) and half a texel of
// that part in uv (zw): lookups stay inside that part.
uniform vec4 uSphereWindow;
vec3 sphereMapTexel(vec2 ndc) {
  vec2 uv = clamp(0.5 * ndc + 0.5, uSphereWindow.zw, 1.0 - uSphereWindow.zw) * uSphereWindow.xy;
  return texture(uReflectionMap, uv).rgb;
}
#endif
#if LOOKUP == 6
// ball_map.h ballDisk for the unit direction m = V d: q = m.xy / sqrt(2 (1 - m.z)) (the rows'
// scale rides along in m.xy). Every direction lands inside the disk; only +Z, which the
// reflector never shows, is singular.
vec3 sphereBallRadiance(vec3 direction) {
  vec3 m = mat3(uSphereViewProj) * normalize(direction);
  return sphereMapTexel(m.xy / sqrt(max(2.0 * (1.0 - m.z), 1e-12)));
}
#endif
#if LOOKUP == 5
vec3 sphereMapRadiance(vec3 direction) {
  vec4 clip = uSphereViewProj * vec4(direction, 0.0);
  float extent = max(abs(clip.x), abs(clip.y));
  // In front of the map's eye: the perspective divide; beside or behind it: the border texel
  // in the direction's image-plane direction.
  return sphereMapTexel(clip.w > 1e-6 * extent ? clip.xy / clip.w : clip.xy / max(extent, 1e-30));
}
#endif

#if LOOKUP == 1 || LOOKUP == 2
// The planar reflection map's texel at this pixel: rgb R, a what its view stored (mirrorAlpha).
vec4 reflectionTexel() {
#if LOOKUP == 1
  return texelFetch(uReflectionMap, ivec2(gl_FragCoord.xy), 0);
#else
  return texture(uReflectionMap, gl_FragCoord.xy * uReflectionTexel + uReflectionOffset);
#endif
}
#endif

#if LOOKUP != 0
vec3 reflectedRadiance(vec3 x, vec3 n) {
#if LOOKUP == 1 || LOOKUP == 2
  return reflectionTexel().rgb;
#elif LOOKUP == 5
  return sphereMapRadiance(reflect(normalize(x - uEye), n));
#elif LOOKUP == 6
  return sphereBallRadiance(reflect(normalize(x - uEye), n));
#elif LOOKUP == 7
  return tracedReflection(x, n);
#else
  return envCorrectedRadiance(x, reflect(normalize(x - uEye), n));
#endif
}
#endif

// ---- main -----------------------------------------------------------------------------------
void main() {
  vec4 a = uBaseColorFactor;
#if VERTEX_COLOR
  a *= vColor;
#endif
#if BASE_COLOR_TEXTURE
  a *= texture(uBaseColorTexture, textureUv(uBaseColorTexCoord, uBaseColorUvTransform));
#endif
#if UNLIT
  outColor = vec4(a.rgb, outputAlpha(vWorldPosition));
#if COMPOSE
  outFactor = vec4(0.0);
#endif
#else
  vec3 e = uEmissive;
#if EMISSIVE_TEXTURE
  e *= texture(uEmissiveTexture, textureUv(uEmissiveTexCoord, uEmissiveUvTransform)).rgb;
#endif
  vec3 n = normalize(vWorldNormal);
  if (uDoubleSided && !gl_FrontFacing) n = -n;
  vec3 x = vWorldPosition;
  vec3 base = e;
#if DIFFUSE
  base += (1.0 - uReflectivity) * a.rgb * diffuseLighting(x, n);
#endif
#if COMPOSE
  outColor = vec4(base, 1.0);
  outFactor = vec4(uReflectivity * uTint * a.rgb, 0.0);
#elif LOOKUP == 1 || LOOKUP == 2
  vec3 factor = uReflectivity * uTint * a.rgb;
  vec4 texel = reflectionTexel();
  outColor = vec4(base + factor * texel.rgb, mirrorAlpha(x, factor, texel.a));
#elif LOOKUP != 0
  outColor = vec4(base + uReflectivity * uTint * a.rgb * reflectedRadiance(x, n), outputAlpha(x));
#else
  outColor = vec4(base, outputAlpha(x));
#endif
#endif
}
