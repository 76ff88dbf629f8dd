#version 450 core
// The plain pass: base colour (factor times one texture lookup) times Lambert from the scene's
// lights and ambient, the least any raster method pays per pixel. No reflections, no emission,
// no vertex colour, no spot cones or ranges.
const float PI = 3.14159265358979;

struct GpuLight {
  vec4 position;   // xyz world position; w: 0 directional, otherwise a point
  vec4 direction;  // xyz unit travel direction
  vec4 radiance;   // rgb colour * intensity
  vec4 cone;
};
layout(std430, binding = 0) readonly buffer Lights { GpuLight lights[]; };
uniform int uLightCount;
uniform vec3 uAmbient;
uniform vec4 uBaseColorFactor;
layout(binding = 0) uniform sampler2D uBaseColorTexture;

in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vUv0;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 n = normalize(vWorldNormal);
  vec3 d = uAmbient;
  for (int i = 0; i < uLightCount; ++i) {
    vec3 toLight = lights[i].position.xyz - vWorldPosition;
    vec3 l = lights[i].position.w == 0.0 ? -lights[i].direction.xyz : normalize(toLight);
    float att = lights[i].position.w == 0.0 ? 1.0 : 1.0 / max(dot(toLight, toLight), 1e-8);
    d += lights[i].radiance.rgb * att * max(0.0, dot(n, l)) / PI;
  }
  vec4 a = uBaseColorFactor * texture(uBaseColorTexture, vUv0);
  outColor = vec4(a.rgb * d, 1.0);
}
