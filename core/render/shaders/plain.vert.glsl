#version 450 core
// The plain pass (core/render/passes/plain_pass.h): the floor a benchmark row is divided by. World
// position and normal, and the first uv set; nothing else.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv0;

uniform mat4 uWorld;         // local -> world
uniform mat3 uNormalMatrix;  // inverse-transpose of mat3(uWorld)
uniform mat4 uViewProj;      // world -> clip (reversed Z)

out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv0;

void main() {
  vec4 world = uWorld * vec4(aPosition, 1.0);
  vWorldPosition = world.xyz;
  vWorldNormal = uNormalMatrix * aNormal;
  vUv0 = aUv0;
  gl_Position = uViewProj * world;
}
