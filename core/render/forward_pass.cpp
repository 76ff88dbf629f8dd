// The forward shader and the pass that draws a scene with it (see forward_pass.h). The GLSL
// below is the executable form of core/SHADING.md: change both together.
//
// Sections: vertex shader · paraboloid tessellation stages · fragment shader · ForwardPass.
#include "core/render/forward_pass.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/base/check.h"

#include "core/gl/pipeline.h"
#include "core/render/lod_select.h"

namespace specula {
namespace {

// ---------------------------------------------------------------------------------------------
// Vertex shader: world position, world normal, uvs and colour; gl_ClipDistance[0] for mirror
// views (ignored while GL_CLIP_DISTANCE0 is disabled). PARABOLOID: the tessellation stages
// below project instead, so this stage only passes the attributes on.
constexpr const char* kVertexShader = R"glsl(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv0;
layout(location = 3) in vec2 aUv1;
layout(location = 4) in vec4 aColor;

uniform mat4 uWorld;         // local -> world
uniform mat3 uNormalMatrix;  // inverse-transpose of mat3(uWorld)
uniform mat4 uViewProj;      // world -> clip (reversed Z)
uniform vec4 uClipPlane;     // world-space plane; keeps dot(uClipPlane, vec4(x, 1)) >= 0

#ifndef PARABOLOID
out gl_PerVertex {
  vec4 gl_Position;
  float gl_ClipDistance[1];
};
#endif
out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv0;
out vec2 vUv1;
out vec4 vColor;

void main() {
  vec4 world = uWorld * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
  vWorldNormal = uNormalMatrix * aNormal;
  vUv0 = aUv0;
  vUv1 = aUv1;
  vColor = aColor;
#ifndef PARABOLOID
  gl_Position = uViewProj * world;
  gl_ClipDistance[0] = dot(uClipPlane, world);
#endif
}
)glsl";

// ---------------------------------------------------------------------------------------------
// Paraboloid tessellation stages (core/render/paraboloid.h, core/SHADING.md "Paraboloid maps").
// A paraboloid projection is not linear: a straight edge becomes a circular arc, so every
// triangle is subdivided, each edge by how far its image strays from a straight one, before
// the evaluation stage projects the vertices. Attributes are interpolated over the flat triangle in world
// space, so the fragment stage gets the same inputs as from the plain vertex stage.

// An edge is split into n segments so that the projections of its points at 1/4, 1/2 and 3/4
// of each lie within kParaboloidTolerance texels of where the segment's straight image puts
// them: the edge's own error e shrinks as 1/n^2 (a smooth curve: a straight line's image is a
// circular arc, and the parameterization along it is smooth), so n = ceil(sqrt(e /
// tolerance)). The error covers the arc and the interpolation of the attributes (depth, world
// position) along it; three probes, since one at the middle misses an edge symmetric about
// its point closest to the eye.
constexpr float kParaboloidTolerance = 0.25f;
// The projection is bounded (|uv| <= tan(75 deg) = 3.7) within 150 degrees of the half's axis.
// An edge reaching beyond is measured on its part within (from its other end to where it
// leaves, by bisection): that part's n segments become n / t over the edge, t its fraction.
// (Both ends in the clipped cone: the cone is convex, so the whole edge is clipped.)
constexpr float kParaboloidCosFinite = -0.866f;

constexpr const char* kTessControlShader = R"glsl(
layout(vertices = 3) out;

uniform mat4 uView;  // world -> view of the half (mirrored in planar reflections)
uniform float uParaboloidCosWidest;
uniform float uParaboloidTexelsPerUv;

in vec3 vWorldPosition[];
in vec3 vWorldNormal[];
in vec2 vUv0[];
in vec2 vUv1[];
in vec4 vColor[];
out vec3 tcWorldPosition[];
out vec3 tcWorldNormal[];
out vec2 tcUv0[];
out vec2 tcUv1[];
out vec4 tcColor[];

// Inside the other hemisphere's cone (convex: under 90 degrees wide), which is clipped?
bool outside(vec3 p) { return -p.z < uParaboloidCosWidest * length(p); }

vec2 paraboloidUv(vec3 p) {
  float d = length(p);
  return p.xy / max(d - p.z, 1e-6 * d + 1e-30);
}

// Segments for the edge a-b, both ends within the bounded part of the projection.
float segments(vec3 a, vec3 b) {
  vec2 ua = paraboloidUv(a), ub = paraboloidUv(b);
  float error = 0.0;
  for (int i = 1; i <= 3; ++i) {
    float q = 0.25 * float(i);
    error = max(error, length(paraboloidUv(mix(a, b, q)) - mix(ua, ub, q)));
  }
  return ceil(sqrt(error * uParaboloidTexelsPerUv / TOLERANCE));
}

bool bounded(vec3 p) { return -p.z >= COS_FINITE * length(p); }

// Segments for the edge a-b (view space, eye at the origin); the GL limit is at least 64.
float edgeLevel(vec3 a, vec3 b) {
  if (outside(a) && outside(b)) return 1.0;  // clipped whole
  bool boundedA = bounded(a), boundedB = bounded(b);
  if (boundedA && boundedB) return clamp(segments(a, b), 1.0, 64.0);
  vec3 near = boundedA ? a : b;  // not both unbounded: that is inside the clipped cone
  vec3 far = boundedA ? b : a;
  float t = 0.0, step = 0.5;  // the bounded fraction, from the near end
  for (int i = 0; i < 12; ++i, step *= 0.5) {
    if (bounded(mix(near, far, t + step))) t += step;
  }
  t = max(t, 1.0 / 64.0);
  return clamp(ceil(max(segments(near, mix(near, far, t)), 1.0) / t), 1.0, 64.0);
}

void main() {
  tcWorldPosition[gl_InvocationID] = vWorldPosition[gl_InvocationID];
  tcWorldNormal[gl_InvocationID] = vWorldNormal[gl_InvocationID];
  tcUv0[gl_InvocationID] = vUv0[gl_InvocationID];
  tcUv1[gl_InvocationID] = vUv1[gl_InvocationID];
  tcColor[gl_InvocationID] = vColor[gl_InvocationID];
  if (gl_InvocationID != 0) return;
  vec3 p0 = (uView * vec4(vWorldPosition[0], 1.0)).xyz;
  vec3 p1 = (uView * vec4(vWorldPosition[1], 1.0)).xyz;
  vec3 p2 = (uView * vec4(vWorldPosition[2], 1.0)).xyz;
  if (outside(p0) && outside(p1) && outside(p2)) {  // a level of 0 discards the patch
    gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = 0.0;
    gl_TessLevelInner[0] = 0.0;
    return;
  }
  // Outer level i is the edge opposite vertex i.
  gl_TessLevelOuter[0] = edgeLevel(p1, p2);
  gl_TessLevelOuter[1] = edgeLevel(p2, p0);
  gl_TessLevelOuter[2] = edgeLevel(p0, p1);
  gl_TessLevelInner[0] = max(gl_TessLevelOuter[0], max(gl_TessLevelOuter[1], gl_TessLevelOuter[2]));
}
)glsl";

// Projects onto the half's paraboloid: uv = (x, y) / (|p| - z) = the unit direction's
// (x, y) / (1 - z), scaled so that the oversized square [-s, s]^2 fills the viewport; depth
// znear / |p| (reversed Z, like an infinite perspective projection but by distance).
// gl_ClipDistance[1] keeps what lies within the widest angle from the axis.
constexpr const char* kTessEvaluationShader = R"glsl(
layout(triangles, equal_spacing, ccw) in;

uniform mat4 uView;
uniform vec4 uClipPlane;
uniform float uParaboloidExtent;  // s
uniform float uParaboloidNear;
uniform float uParaboloidCosWidest;

in vec3 tcWorldPosition[];
in vec3 tcWorldNormal[];
in vec2 tcUv0[];
in vec2 tcUv1[];
in vec4 tcColor[];
out gl_PerVertex {
  vec4 gl_Position;
  float gl_ClipDistance[2];
};
out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv0;
out vec2 vUv1;
out vec4 vColor;

void main() {
  vec3 b = gl_TessCoord;
  vec3 world = b.x * tcWorldPosition[0] + b.y * tcWorldPosition[1] + b.z * tcWorldPosition[2];
  vWorldPosition = world;
  vWorldNormal = b.x * tcWorldNormal[0] + b.y * tcWorldNormal[1] + b.z * tcWorldNormal[2];
  vUv0 = b.x * tcUv0[0] + b.y * tcUv0[1] + b.z * tcUv0[2];
  vUv1 = b.x * tcUv1[0] + b.y * tcUv1[1] + b.z * tcUv1[2];
  vColor = b.x * tcColor[0] + b.y * tcColor[1] + b.z * tcColor[2];
  vec3 p = (uView * vec4(world, 1.0)).xyz;
  float dist = length(p);
  // Towards the other pole |p| - z goes to 0: such vertices are clipped (ClipDistance[1]).
  vec2 uv = p.xy / max(dist - p.z, 1e-6 * dist + 1e-30);
  gl_Position = vec4(uv / uParaboloidExtent, uParaboloidNear / max(dist, 1e-30), 1.0);
  gl_ClipDistance[0] = dot(uClipPlane, vec4(world, 1.0));
  gl_ClipDistance[1] = -p.z - uParaboloidCosWidest * dist;
}
)glsl";

// ---------------------------------------------------------------------------------------------
// Fragment shader: L = E + (1 - r) * A * D + r * tint * A * R (core/SHADING.md).
// COMPOSE (the stencil reflections' variant) writes the base shading and, as a second output
// for dual-source blending, the factor r * tint * A that multiplies the R already in the
// framebuffer; otherwise R comes from the reflection map as uReflection says.
constexpr const char* kFragmentShader = R"glsl(
const float PI = 3.14159265358979;

struct GpuLight {
  vec4 position;   // xyz world position; w: 0 directional, 1 point, 2 spot
  vec4 direction;  // xyz unit travel direction; w: range (0 = infinite)
  vec4 radiance;   // rgb colour * intensity
  vec4 cone;       // x cos(outer); y max(1e-4, cos(inner) - cos(outer))
};
layout(std430, binding = 0) readonly buffer Lights { GpuLight lights[]; };
uniform int uLightCount;
uniform vec3 uAmbient;
uniform vec3 uEye;

uniform vec4 uBaseColorFactor;
uniform bool uHasBaseColorTexture;
uniform int uBaseColorTexCoord;
uniform mat3 uBaseColorUvTransform;
layout(binding = 0) uniform sampler2D uBaseColorTexture;

uniform vec3 uEmissive;  // emissiveFactor * emissiveStrength
uniform bool uHasEmissiveTexture;
uniform int uEmissiveTexCoord;
uniform mat3 uEmissiveUvTransform;
layout(binding = 1) uniform sampler2D uEmissiveTexture;

uniform bool uUnlit;
uniform bool uDoubleSided;
// R: 0 = none (R = 0); 1 = texelFetch of the map at this fragment's pixel (the map shares the
// target's pixel grid: texel for pixel); 2 = bilinear lookup at the pixel centre, normalised by
// uv = gl_FragCoord.xy * uReflectionTexel + uReflectionOffset (a map smaller than the target,
// or an area-scaled reflection's part of its map).
uniform int uReflection;
uniform vec2 uReflectionTexel;
uniform vec2 uReflectionOffset;
layout(binding = 2) uniform sampler2D uReflectionMap;
// 3 = the curved reflector's cube map in the mirror direction (core/SHADING.md: curved
// reflectors mirror about the shading normal).
layout(binding = 3) uniform samplerCube uReflectionCube;
// 4 = the curved reflector's dual-paraboloid map (core/render/paraboloid.h): both halves side
// by side in one 2N x N texture.
layout(binding = 4) uniform sampler2D uReflectionParaboloid;
// 5 = the view-dependent sphere map (a wide perspective render from the reflector's centre
// towards the eye): the mirror direction's clip position under uSphereViewProj, clamped to the
// map (directions behind it or outside it take the nearest border texel).
uniform mat4 uSphereViewProj;
uniform float uReflectivity;  // r = Object::reflectivity
uniform vec3 uTint;           // Object::tint

in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vUv0;
in vec2 vUv1;
in vec4 vColor;
#ifdef COMPOSE
layout(location = 0, index = 0) out vec4 outColor;
layout(location = 0, index = 1) out vec4 outFactor;
#else
layout(location = 0) out vec4 outColor;
#endif

vec2 textureUv(int texCoord, mat3 transform) {
  vec2 uv = texCoord == 1 ? vUv1 : vUv0;
  return (transform * vec3(uv, 1.0)).xy;
}

// D: ambient plus the cosine-weighted irradiance / pi of every light (no shadows).
vec3 diffuseLighting(vec3 x, vec3 n) {
  vec3 d = uAmbient;
  for (int i = 0; i < uLightCount; ++i) {
    GpuLight light = lights[i];
    vec3 l;
    float att = 1.0;
    if (light.position.w == 0.0) {
      l = -light.direction.xyz;
    } else {
      vec3 toLight = light.position.xyz - x;
      float d2 = dot(toLight, toLight);
      if (d2 <= 0.0) continue;  // x at the light: no defined direction
      float dist = sqrt(d2);
      l = toLight / dist;
      att = 1.0 / max(d2, 1e-8);
      float range = light.direction.w;
      if (range > 0.0) {
        float q = dist / range;
        float window = clamp(1.0 - q * q * q * q, 0.0, 1.0);
        att *= window * window;
      }
      if (light.position.w == 2.0) {
        float t = clamp((dot(light.direction.xyz, -l) - light.cone.x) / light.cone.y, 0.0, 1.0);
        att *= t * t;
      }
    }
    d += light.radiance.rgb * att * max(0.0, dot(n, l)) / PI;
  }
  return d;
}

// ---- Environment lookups of curved reflectors (core/SHADING.md "Corrected environment
// lookups"). envFetch is the one place that reads the map for a direction from its centre.
uniform int uEnvCorrection;  // 0 off (the mirror direction), 1 distance impostor, 2 proxy box
uniform vec4 uEnvCentre;     // xyz: the map's centre (world); w: its reflector's bounding radius
uniform vec3 uEnvBoxMin;     // the proxy box (world), for 2
uniform vec3 uEnvBoxMax;
// Face rendering: w > 0 writes alpha = w / |x - xyz|, the relative inverse distance that
// distance impostors store (0 = the background, infinitely far); w = 0 writes alpha 1.
uniform vec4 uDistanceOutput;

// The alpha written for a surface point x (clamped: fp16 maps, and nothing nearer than the
// faces' near plane at 1/100 radius is drawn anyway).
float outputAlpha(vec3 x) {
  if (!(uDistanceOutput.w > 0.0)) return 1.0;
  return min(uDistanceOutput.w / max(length(x - uDistanceOutput.xyz), 1e-30), 1e4);
}

// The map's texel for a direction from its centre: rgb radiance, a = radius / distance. The
// map is the cube map (uReflection 3) or the dual-paraboloid map (4).
// lod > 0: a coarser level of a prefiltered map (glossy reflectors, core/SHADING.md).
vec4 paraboloidFetchLod(vec3 dirFromCentre, float lod);
uniform float uEnvLod;
vec4 envFetchLod(vec3 dirFromCentre, float lod) {
  return uReflection == 4 ? paraboloidFetchLod(dirFromCentre, lod)
                          : textureLod(uReflectionCube, dirFromCentre, lod);
}
vec4 envFetch(vec3 dirFromCentre) { return envFetchLod(dirFromCentre, 0.0); }

// Distance impostors (Szirmay-Kalos et al. 2005). The mirror ray is p(t) = xr + t r, xr the
// shaded point relative to the centre in units of the radius. Its points are parametrised by
// s in [0, 1] with t = L s / (1 - s), L = |xr|: then 1 / |p| falls linearly in s along a radial
// ray, so the gap g(s) = 1 / |p| - stored(p / |p|) is nearly linear and the secant converges
// fast. g > 0 in front of the stored surface, g < 0 behind it; s = 1 is the direction r at
// infinity, where g = -stored(r). Returns the direction from the centre to the hit.
const int ENV_LINEAR_STEPS = 12;
const int ENV_SECANT_STEPS = 8;

float envGap(vec3 xr, vec3 r, float l, float s, out vec3 dir) {
  if (s >= 1.0) {
    dir = r;
    return -envFetch(r).a;
  }
  vec3 p = xr + r * (l * s / (1.0 - s));
  float len = length(p);
  if (len < 1e-6) {  // through the centre: no direction of its own, and nothing is that close
    dir = r;
    return 1.0;
  }
  dir = p / len;
  return 1.0 / len - envFetch(dir).a;
}

vec3 distanceCorrectedDirection(vec3 x, vec3 r) {
  float radius = max(uEnvCentre.w, 1e-30);
  vec3 xr = (x - uEnvCentre.xyz) / radius;
  float l = length(xr);
  if (!(l > 1e-4)) return r;  // at the centre the map is exact
  vec3 dir0 = xr / l;
  float g0 = 1.0 / l - envFetch(dir0).a;
  if (!(g0 > 0.0)) return dir0;  // x itself is at or behind the stored surface: the hit is x
  // Linear search for the first sample behind the stored surface...
  float a = 0.0, ga = g0, b = 1.0, gb = 0.0;
  vec3 dir = r;
  bool found = false;
  for (int i = 1; i <= ENV_LINEAR_STEPS && !found; ++i) {
    float s = float(i) / float(ENV_LINEAR_STEPS);
    float g = envGap(xr, r, l, s, dir);
    if (g < 0.0) {
      b = s;
      gb = g;
      found = true;
    } else {
      a = s;
      ga = g;
    }
  }
  if (!found) return r;  // nothing stored along the ray (the background): at infinity
  // ...then false position (Illinois) on the bracket a (in front) .. b (behind).
  int side = 0;
  for (int k = 0; k < ENV_SECANT_STEPS; ++k) {
    float s = (ga * b - gb * a) / (ga - gb);  // ga > 0 > gb: a finite point inside [a, b]
    float g = envGap(xr, r, l, s, dir);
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
  envGap(xr, r, l, (ga * b - gb * a) / (ga - gb), dir);
  return dir;
}

// Box projection: where the ray leaves the proxy box, seen from the centre. A ray that
// leaves it behind x (x outside the box, looking away) keeps its own direction.
vec3 boxCorrectedDirection(vec3 x, vec3 r) {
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

vec3 envDirection(vec3 x, vec3 r) {
  if (uEnvCorrection == 1) return distanceCorrectedDirection(x, r);
  if (uEnvCorrection == 2) return boxCorrectedDirection(x, r);
  return r;
}

// The dual-paraboloid map's radiance in world direction `dirFromCentre` (from the map's
// centre, any length): the half by the sign of y, uv = (x, z) / (1 + y) or (x, -z) / (1 - y),
// scaled into the half's oversized square (the rim lies PARABOLOID_BORDER texels inside its
// edge, so bilinear filtering at the rim never reads the other half).
vec4 paraboloidFetchLod(vec3 dirFromCentre, float lod) {
  vec3 d = normalize(dirFromCentre);
  float size = float(textureSize(uReflectionParaboloid, 0).y);
  float inner = 1.0 - 2.0 * PARABOLOID_BORDER / size;  // 1 / s
  bool up = d.y >= 0.0;
  vec2 uv = up ? vec2(d.x, d.z) / (1.0 + d.y) : vec2(d.x, -d.z) / (1.0 - d.y);
  vec2 st = 0.5 + 0.5 * inner * uv;
  return textureLod(uReflectionParaboloid, vec2((st.x + (up ? 0.0 : 1.0)) * 0.5, st.y), lod);
}

// R: radiance arriving along the mirror direction, from the reflection map of this recursion
// level. At the recursion limit it is 0, so a perfect mirror shows black there.
uniform vec4 uSphereWindow;
vec3 sphereMapRadiance(vec3 direction) {
  vec4 clip = uSphereViewProj * vec4(direction, 0.0);
  float extent = max(abs(clip.x), abs(clip.y));
  // In front of the map's eye: the perspective divide; beside or behind it: the border texel
  // in the direction's image-plane direction.
  vec2 ndc = clip.w > 1e-6 * extent ? clip.xy / clip.w : clip.xy / max(extent, 1e-30);
  // uSphereWindow: the part of the map the sphere map was drawn into (xy, area-scaled maps)
  // and half a texel of it (zw): lookups stay inside that part.
  vec2 uv = clamp(0.5 * ndc + 0.5, uSphereWindow.zw, 1.0 - uSphereWindow.zw) * uSphereWindow.xy;
  return texture(uReflectionMap, uv).rgb;
}

vec3 reflectedRadiance(vec3 x, vec3 n) {
  if (uReflection == 5) return sphereMapRadiance(reflect(normalize(x - uEye), n));
  if (uReflection == 3 || uReflection == 4)
    return envFetchLod(envDirection(x, reflect(normalize(x - uEye), n)), uEnvLod).rgb;
  if (uReflection == 1) return texelFetch(uReflectionMap, ivec2(gl_FragCoord.xy), 0).rgb;
  if (uReflection == 2)
    return texture(uReflectionMap, gl_FragCoord.xy * uReflectionTexel + uReflectionOffset).rgb;
  return vec3(0.0);
}

void main() {
  vec4 a = uBaseColorFactor * vColor;
  if (uHasBaseColorTexture) {
    a *= texture(uBaseColorTexture, textureUv(uBaseColorTexCoord, uBaseColorUvTransform));
  }
  if (uUnlit) {
    outColor = vec4(a.rgb, outputAlpha(vWorldPosition));
#ifdef COMPOSE
    outFactor = vec4(0.0);
#endif
    return;
  }
  vec3 e = uEmissive;
  if (uHasEmissiveTexture) {
    e *= texture(uEmissiveTexture, textureUv(uEmissiveTexCoord, uEmissiveUvTransform)).rgb;
  }
  vec3 n = normalize(vWorldNormal);
  if (uDoubleSided && !gl_FrontFacing) n = -n;
  vec3 x = vWorldPosition;
  vec3 base = e + (1.0 - uReflectivity) * a.rgb * diffuseLighting(x, n);
#ifdef COMPOSE
  outColor = vec4(base, 1.0);
  outFactor = vec4(uReflectivity * uTint * a.rgb, 0.0);
#else
  outColor = vec4(base + uReflectivity * uTint * a.rgb * reflectedRadiance(x, n), outputAlpha(x));
#endif
}
)glsl";

// Texture unit of each material texture and of the reflection map (the layout(binding) above).
constexpr int kBaseColorUnit = 0;
constexpr int kEmissiveUnit = 1;
constexpr int kReflectionUnit = 2;
constexpr int kCubeUnit = 3;
constexpr int kParaboloidUnit = 4;

int texCoordOf(const TextureRef& ref) {
  return ref.transform.texCoord >= 0 ? ref.transform.texCoord : ref.texCoord;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ForwardPass

ForwardPass::Locations ForwardPass::locationsOf(const gl::Program& p) {
  Locations loc{};
  loc.world = p.uniformLocation("uWorld");
  loc.normalMatrix = p.uniformLocation("uNormalMatrix");
  loc.viewProj = p.uniformLocation("uViewProj");
  loc.clipPlane = p.uniformLocation("uClipPlane");
  loc.eye = p.uniformLocation("uEye");
  loc.lightCount = p.uniformLocation("uLightCount");
  loc.ambient = p.uniformLocation("uAmbient");
  loc.baseColorFactor = p.uniformLocation("uBaseColorFactor");
  loc.hasBaseColorTexture = p.uniformLocation("uHasBaseColorTexture");
  loc.baseColorTexCoord = p.uniformLocation("uBaseColorTexCoord");
  loc.baseColorUvTransform = p.uniformLocation("uBaseColorUvTransform");
  loc.emissive = p.uniformLocation("uEmissive");
  loc.hasEmissiveTexture = p.uniformLocation("uHasEmissiveTexture");
  loc.emissiveTexCoord = p.uniformLocation("uEmissiveTexCoord");
  loc.emissiveUvTransform = p.uniformLocation("uEmissiveUvTransform");
  loc.unlit = p.uniformLocation("uUnlit");
  loc.doubleSided = p.uniformLocation("uDoubleSided");
  loc.reflectivity = p.uniformLocation("uReflectivity");
  loc.tint = p.uniformLocation("uTint");
  loc.reflection = p.uniformLocation("uReflection");
  loc.reflectionTexel = p.uniformLocation("uReflectionTexel");
  loc.reflectionOffset = p.uniformLocation("uReflectionOffset");
  loc.sphereWindow = p.uniformLocation("uSphereWindow");
  loc.sphereViewProj = p.uniformLocation("uSphereViewProj");
  loc.envCorrection = p.uniformLocation("uEnvCorrection");
  loc.envCentre = p.uniformLocation("uEnvCentre");
  loc.envBoxMin = p.uniformLocation("uEnvBoxMin");
  loc.envBoxMax = p.uniformLocation("uEnvBoxMax");
  loc.distanceOutput = p.uniformLocation("uDistanceOutput");
  loc.envLod = p.uniformLocation("uEnvLod");
  loc.view = p.uniformLocation("uView");
  loc.paraboloidExtent = p.uniformLocation("uParaboloidExtent");
  loc.paraboloidNear = p.uniformLocation("uParaboloidNear");
  loc.paraboloidCosWidest = p.uniformLocation("uParaboloidCosWidest");
  loc.paraboloidTexelsPerUv = p.uniformLocation("uParaboloidTexelsPerUv");
  return loc;
}

Result<ForwardPass> ForwardPass::create(Output output) {
  const std::string header =
      std::string("#version 450 core\n") + (output == Output::Compose ? "#define COMPOSE 1\n" : "") +
      "#define PARABOLOID_BORDER " + std::to_string(kParaboloidBorder) + ".0\n";
  const std::string vertex = header + kVertexShader;
  const std::string fragment = header + kFragmentShader;
  const std::string name = output == Output::Compose ? "forward compose" : "forward";
  Result<gl::Program> program =
      gl::Program::build(name, {{gl::ShaderStage::Vertex, vertex, name + ".vert"},
                                {gl::ShaderStage::Fragment, fragment, name + ".frag"}});
  if (!program) return program.error();
  ForwardPass pass;
  pass.mOutput = output;
  pass.mProgram = std::move(program).value();
  pass.mPlainLoc = locationsOf(pass.mProgram);
  if (output == Output::Radiance) {  // the stencil method's composition never draws a paraboloid
    const std::string tessHeader = header + "#define PARABOLOID 1\n";
    const std::string segment = "#define TOLERANCE " + std::to_string(kParaboloidTolerance) +
                                "\n#define COS_FINITE " + std::to_string(kParaboloidCosFinite) +
                                "\n";
    const std::string pname = name + " paraboloid";
    const std::string pvertex = tessHeader + kVertexShader;
    const std::string control = tessHeader + segment + kTessControlShader;
    const std::string evaluation = tessHeader + kTessEvaluationShader;
    Result<gl::Program> paraboloid = gl::Program::build(
        pname, {{gl::ShaderStage::Vertex, pvertex, pname + ".vert"},
                {gl::ShaderStage::TessControl, control, pname + ".tesc"},
                {gl::ShaderStage::TessEvaluation, evaluation, pname + ".tese"},
                {gl::ShaderStage::Fragment, fragment, pname + ".frag"}});
    if (!paraboloid) return paraboloid.error();
    pass.mParaboloidProgram = std::move(paraboloid).value();
    pass.mParaboloidLoc = locationsOf(pass.mParaboloidProgram);
  }
  gl::SamplerDesc mapSampler;  // linear, clamped: a scaled lookup never wraps around the map
  mapSampler.wrapS = gl::WrapMode::ClampToEdge;
  mapSampler.wrapT = gl::WrapMode::ClampToEdge;
  pass.mMapSampler = gl::Sampler::create(mapSampler, "reflection map sampler");
  gl::SamplerDesc mipSampler = mapSampler;
  mipSampler.mipmap = gl::MipmapMode::Linear;
  pass.mMipSampler = gl::Sampler::create(mipSampler, "prefiltered map sampler");
  Result<gl::CubeTexture> black = gl::CubeTexture::create(1, gl::TextureFormat::RGBA16F, "black cube");
  if (!black) return black.error();
  pass.mBlackCube = std::move(black).value();
  const float zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  pass.mBlackCube.clear(zero);
  return pass;
}

void ForwardPass::draw(const GpuScene& gpu, const Scene& scene, const PassView& view) {
  begin(gpu, scene, view);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) drawObject(gpu, scene, i);
}

void ForwardPass::begin(const GpuScene& gpu, const Scene& scene, const PassView& view,
                        const PassState& passState) {
  SPECULA_CHECK(mOutput == Output::Compose || !passState.composeReflection);
  mParaboloid = view.paraboloid.has_value();
  SPECULA_CHECK(!mParaboloid || mParaboloidProgram.valid());
  mActive = mParaboloid ? &mParaboloidProgram : &mProgram;
  mLoc = mParaboloid ? mParaboloidLoc : mPlainLoc;
  const gl::Program& p = *mActive;
  p.set(mLoc.viewProj, view.projection * view.viewMatrix);
  if (mParaboloid) {
    p.set(mLoc.view, view.viewMatrix);
    p.set(mLoc.paraboloidExtent, view.paraboloid->extent);
    p.set(mLoc.paraboloidNear, view.paraboloid->znear);
    p.set(mLoc.paraboloidCosWidest, view.paraboloid->cosWidest);
    p.set(mLoc.paraboloidTexelsPerUv, view.paraboloid->texelsPerUv);
  }
  p.set(mLoc.clipPlane, view.clipPlane.value_or(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)));
  p.set(mLoc.eye, view.eye);
  p.set(mLoc.lightCount, gpu.lightCount());
  p.set(mLoc.ambient, scene.ambient);
  const bool distance = mDistanceOutput.has_value() && mOutput == Output::Radiance;
  p.set(mLoc.distanceOutput, distance ? glm::vec4(mDistanceOutput->centre, mDistanceOutput->radius)
                                      : glm::vec4(0.0f));

  gl::useProgram(p);
  gl::bindVertexArray(gpu.vertexArray());
  gl::bindStorageBuffer(kLightBufferBinding, gpu.lightBuffer());
  // A texture is always bound to the map unit, so the sampler is complete even when unused.
  gl::bindTexture(kReflectionUnit, gpu.whiteTexture());
  gl::bindSampler(kReflectionUnit, mMapSampler);
  gl::bindCubeTexture(kCubeUnit, mBlackCube);  // filters with its own (clamped) parameters
  gl::bindTexture(kParaboloidUnit, gpu.whiteTexture());
  gl::bindSampler(kParaboloidUnit, mMapSampler);

  gl::PipelineState state;  // reversed-Z depth test (Greater), zero-to-one clip space
  state.clipDistance0 = view.clipPlane.has_value();
  state.clipDistance1 = mParaboloid;  // the other hemisphere
  state.scissorTest = passState.scissor;
  state.stencil = passState.stencil;
  state.colorWrite = passState.colorWrite;
  state.depthWrite = passState.depthWrite;
  state.depthFunc = passState.depthFunc;
  state.blendAddScaledDestination = passState.composeReflection;
  gl::applyPipelineState(state);
  mApplied = state;
  mMirrored = view.mirrored;
  mBegun = true;
  mLodBudget = mLod.enabled ? lodPixelBudget(mLod.pixels, view.level) : 0.0f;
  if (mLodBudget > 0.0f) {
    mLodView = view;
    gl::currentViewportSize(mGridWidth, mGridHeight);
  }
}

std::size_t ForwardPass::lodLevelOf(const GpuMeshRange& range, const Object& object) const {
  if (!(mLodBudget > 0.0f) || range.levels.size() < 2) return 0;
  // A planar mirror's map is traced from its full triangles and looked up texel for pixel.
  if (object.reflector == ReflectorClass::Planar) return 0;
  const float scale = maxScale(object.world);
  const glm::vec3 centre = glm::vec3(object.world * glm::vec4(range.centre, 1.0f));
  const float pixelsPerUnit =
      pixelsPerWorldUnit(mLodView, mGridWidth, mGridHeight, centre, range.radius * scale);
  return selectLodLevel(range.levels, pixelsPerUnit * scale, mLodBudget);
}

void ForwardPass::setEnvLookup(const EnvLookup& env) const {
  const int correction = env.correction == EnvCorrection::Distance ? 1
                         : env.correction == EnvCorrection::Box    ? 2
                                                                   : 0;
  const gl::Program& p = *mActive;
  p.set(mLoc.envCorrection, correction);
  p.set(mLoc.envCentre, glm::vec4(env.centre, env.radius));
  p.set(mLoc.envBoxMin, env.box.min);
  p.set(mLoc.envBoxMax, env.box.max);
  p.set(mLoc.envLod, env.lod);
}

bool ForwardPass::drawObject(const GpuScene& gpu, const Scene& scene, std::size_t index,
                             const ReflectionInput& reflection) {
  SPECULA_CHECK(mBegun && index < scene.objects.size());
  const Object& object = scene.objects[index];
  const glm::mat3 linear(object.world);
  const float determinant = glm::determinant(linear);
  if (determinant == 0.0f || !std::isfinite(determinant)) return false;  // degenerate: invisible
  const Mesh& mesh = scene.meshes[static_cast<std::size_t>(object.mesh)];
  const Material& material = scene.materialOf(mesh);
  const gl::Program& p = *mActive;

  // glTF: a negative determinant flips the winding of the front face; so does a mirror view.
  gl::PipelineState state = mApplied;
  const bool flipped = (determinant < 0.0f) != mMirrored;
  state.frontFace = flipped ? gl::FrontFace::Clockwise : gl::FrontFace::CounterClockwise;
  state.cull = material.doubleSided ? gl::CullMode::None : gl::CullMode::Back;
  if (!(state == mApplied)) {  // only winding and culling change between objects
    gl::applyPipelineState(state);
    mApplied = state;
  }

  p.set(mLoc.world, object.world);
  p.set(mLoc.normalMatrix, glm::transpose(glm::inverse(linear)));
  p.set(mLoc.baseColorFactor, material.baseColorFactor);
  p.set(mLoc.emissive, material.emissiveFactor * material.emissiveStrength);
  p.set(mLoc.unlit, material.unlit ? 1 : 0);
  p.set(mLoc.doubleSided, material.doubleSided ? 1 : 0);
  p.set(mLoc.reflectivity, object.reflectivity);
  p.set(mLoc.tint, object.tint);

  const TextureRef& base = material.baseColorTexture;
  p.set(mLoc.hasBaseColorTexture, base.valid() ? 1 : 0);
  p.set(mLoc.baseColorTexCoord, texCoordOf(base));
  p.set(mLoc.baseColorUvTransform, base.transform.matrix());
  gl::bindTexture(kBaseColorUnit, base.valid() ? gpu.image(base.image) : gpu.whiteTexture());
  gl::bindSampler(kBaseColorUnit, gpu.sampler(base.wrapS, base.wrapT));

  const TextureRef& emissive = material.emissiveTexture;
  p.set(mLoc.hasEmissiveTexture, emissive.valid() ? 1 : 0);
  p.set(mLoc.emissiveTexCoord, texCoordOf(emissive));
  p.set(mLoc.emissiveUvTransform, emissive.transform.matrix());
  gl::bindTexture(kEmissiveUnit, emissive.valid() ? gpu.image(emissive.image) : gpu.whiteTexture());
  gl::bindSampler(kEmissiveUnit, gpu.sampler(emissive.wrapS, emissive.wrapT));

  int lookup = 0;
  if (reflection.lookup == ReflectionLookup::CubeMap) {
    if (reflection.cube != nullptr) {
      lookup = 3;
      gl::bindCubeTexture(kCubeUnit, *reflection.cube);
      setEnvLookup(reflection.env);
    }
  } else if (reflection.lookup == ReflectionLookup::SphereMap) {
    if (reflection.map != nullptr) {
      lookup = 5;
      gl::bindTexture(kReflectionUnit, *reflection.map);
      p.set(mLoc.sphereViewProj, reflection.sphereViewProj);
      p.set(mLoc.sphereWindow, reflection.sphereWindow);
    }
  } else if (reflection.lookup == ReflectionLookup::Paraboloid) {
    if (reflection.map != nullptr) {
      lookup = 4;
      gl::bindTexture(kParaboloidUnit, *reflection.map);
      gl::bindSampler(kParaboloidUnit, reflection.map->levels() > 1 ? mMipSampler : mMapSampler);
      setEnvLookup(reflection.env);
    }
  } else if (reflection.map != nullptr && reflection.lookup != ReflectionLookup::None) {
    lookup = reflection.lookup == ReflectionLookup::TexelFetch ? 1 : 2;
    gl::bindTexture(kReflectionUnit, *reflection.map);
    p.set(mLoc.reflectionTexel,
          reflection.mapScale /
              glm::vec2(static_cast<float>(std::max(1, reflection.targetSize.x)),
                        static_cast<float>(std::max(1, reflection.targetSize.y))));
    p.set(mLoc.reflectionOffset, reflection.mapOffset);
  }
  p.set(mLoc.reflection, lookup);

  const GpuMeshRange& range = gpu.mesh(object.mesh);
  const std::size_t level = lodLevelOf(range, object);
  const int indexCount = level == 0 ? range.indexCount
                                    : static_cast<int>(range.levels[level].indexCount);
  const std::size_t firstIndex = level == 0 ? range.firstIndex : range.levels[level].firstIndex;
  if (mParaboloid) {
    gl::drawTrianglePatches(indexCount, firstIndex, range.baseVertex);
  } else {
    gl::drawTriangles(indexCount, firstIndex, range.baseVertex);
  }
  mCounts.triangles += indexCount / 3;
  mCounts.fullTriangles += range.indexCount / 3;
  ++mCounts.objects;
  if (level > 0) ++mCounts.reducedObjects;
  return true;
}

}  // namespace specula
