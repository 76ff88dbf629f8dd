#version 450 core
// Forward vertex stage (core/render/passes/forward_pass.h): world position, world normal, uvs and
// colour; gl_ClipDistance[0] for mirror views (ignored while GL_CLIP_DISTANCE0 is disabled).
// PARABOLOID or BALL: the tessellation stages project instead, so this stage only passes
// attributes on.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv0;
layout(location = 3) in vec2 aUv1;
layout(location = 4) in vec4 aColor;

uniform mat4 uWorld;         // local -> world
uniform mat3 uNormalMatrix;  // inverse-transpose of mat3(uWorld)
uniform mat4 uViewProj;      // world -> clip (reversed Z)
uniform vec4 uClipPlane;     // world-space plane; keeps dot(uClipPlane, vec4(x, 1)) >= 0

#if !defined(PARABOLOID) && !defined(BALL)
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
#if !defined(PARABOLOID) && !defined(BALL)
  gl_Position = uViewProj * world;
  gl_ClipDistance[0] = dot(uClipPlane, world);
#endif
}
