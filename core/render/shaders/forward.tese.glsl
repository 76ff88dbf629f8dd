#version 450 core
// Paraboloid tessellation evaluation: projects onto the half's paraboloid, uv = (x, y) / (|p| -
// z) scaled so that the oversized square [-s, s]^2 fills the viewport; depth znear / |p|
// (reversed Z, by distance). gl_ClipDistance[1] keeps what lies within the widest angle.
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
