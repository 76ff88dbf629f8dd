#version 450 core
// Tessellation control of the non-linear projections: paraboloid halves (core/render/
// paraboloid.h, core/SHADING.md "Paraboloid maps") and, with BALL, the view-dependent ball
// sphere maps (core/render/curved/ball_map.h). A straight edge's image is a curve (on a paraboloid
// a circular arc), so each edge is split by how far its image strays from a straight one
// (forward_pass.cpp: kParaboloidTolerance, the TOLERANCE and COS_FINITE the program defines).
layout(vertices = 3) out;

uniform mat4 uView;  // world -> view of the half or map (mirrored in planar reflections)
uniform float uTessCosWidest;      // PassView: ParaboloidProjection or BallProjection cosWidest
uniform float uTessTexelsPerUnit;  // texels per unit of uv (paraboloid) or q (ball)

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

// Inside the clipped cone around +Z (convex: under 90 degrees wide): the other hemisphere of
// a paraboloid half, the singular direction of a ball map.
bool outside(vec3 p) { return -p.z < uTessCosWidest * length(p); }

#ifdef BALL
// |p| - z without its cancellation towards +Z (ball_map.cpp ballDisk).
float ballAway(vec3 p, float d) { return p.z > 0.0 ? dot(p.xy, p.xy) / (d + p.z) : d - p.z; }
// ball_map.h ballDisk: q = p.xy / sqrt(2 |p| (|p| - z)).
vec2 projectedUv(vec3 p) {
  float d = length(p);
  return p.xy / sqrt(max(2.0 * d * ballAway(p, d), 1e-12 * d * d + 1e-30));
}
#else
vec2 projectedUv(vec3 p) {
  float d = length(p);
  return p.xy / max(d - p.z, 1e-6 * d + 1e-30);
}
#endif

// Segments for the edge a-b, both ends within the bounded part of the projection: the
// projections of its points at 1/4, 1/2 and 3/4 must lie within TOLERANCE texels of where the
// segment's straight image puts them. The error e shrinks as 1/n^2 (a straight line's image is
// a smooth circular arc), so n = ceil(sqrt(e / TOLERANCE)); three probes, since one at the
// middle misses an edge symmetric about its point closest to the eye.
float segments(vec3 a, vec3 b) {
  vec2 ua = projectedUv(a), ub = projectedUv(b);
  float error = 0.0;
  for (int i = 1; i <= 3; ++i) {
    float q = 0.25 * float(i);
    error = max(error, length(projectedUv(mix(a, b, q)) - mix(ua, ub, q)));
  }
  return ceil(sqrt(error * uTessTexelsPerUnit / TOLERANCE));
}

#ifdef BALL
// The ball's image is bounded everywhere (|q| <= 1); only the clipped cone is left out.
bool bounded(vec3 p) { return !outside(p); }
#else
bool bounded(vec3 p) { return -p.z >= COS_FINITE * length(p); }
#endif

// Segments for the edge a-b (view space, eye at the origin); the GL limit is at least 64. The
// paraboloid is bounded within COS_FINITE of the half's axis (150 degrees), the ball outside
// its clipped cone: an edge reaching beyond is measured on its part within (found by
// bisection), whose n segments become n / t over the edge, t its fraction.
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
