#version 450 core
// Tessellation evaluation of the non-linear projections. Paraboloid halves: uv = (x, y) /
// (|p| - z) scaled so that the oversized square [-s, s]^2 fills the viewport. BALL (ball
// sphere maps, core/render/curved/ball_map.h): q = (x, y) / sqrt(2 |p| (|p| - z)) times the disk's
// scale; the geometry stage (forward.geom.glsl) then drops what is torn across the rim, so the
// outputs take its input names. Depth znear / |p| (reversed Z, by distance).
// gl_ClipDistance[1] keeps what lies within the widest angle.
layout(triangles, equal_spacing, ccw) in;

uniform mat4 uView;
uniform vec4 uClipPlane;
uniform float uTessNear;
uniform float uTessCosWidest;
#ifdef BALL
uniform vec2 uBallScale;  // BallProjection::scale
#define vWorldPosition teWorldPosition
#define vWorldNormal teWorldNormal
#define vUv0 teUv0
#define vUv1 teUv1
#define vColor teColor
#else
uniform float uParaboloidExtent;  // s
#endif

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
  // Towards +Z |p| - z goes to 0: such vertices are clipped (ClipDistance[1]).
#ifdef BALL
  // dist - z without its cancellation towards +Z (ball_map.cpp ballDisk).
  float away = p.z > 0.0 ? dot(p.xy, p.xy) / (dist + p.z) : dist - p.z;
  vec2 q = p.xy / sqrt(max(2.0 * dist * away, 1e-12 * dist * dist + 1e-30));
  gl_Position = vec4(q * uBallScale, uTessNear / max(dist, 1e-30), 1.0);
#else
  vec2 uv = p.xy / max(dist - p.z, 1e-6 * dist + 1e-30);
  gl_Position = vec4(uv / uParaboloidExtent, uTessNear / max(dist, 1e-30), 1.0);
#endif
  gl_ClipDistance[0] = dot(uClipPlane, vec4(world, 1.0));
  gl_ClipDistance[1] = -p.z - uTessCosWidest * dist;
}
