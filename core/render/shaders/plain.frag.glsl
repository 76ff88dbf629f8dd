#version 450 core
// The plain pass: base colour (factor times one texture lookup) times Lambert from the scene's
// lights and ambient, the least any raster method pays per pixel. No reflections, emission,
// vertex colour, spot cones or ranges. LIGHT_COUNT (defined by PlainPass, 0 = ambient only):
// the lights are uniform arrays of that size, so the loop unrolls.
const float PI = 3.14159265358979;

#if LIGHT_COUNT > 0
uniform vec4 uLightPosition[LIGHT_COUNT];   // xyz world position; w: 0 directional
uniform vec4 uLightDirection[LIGHT_COUNT];  // xyz unit travel direction
uniform vec4 uLightRadiance[LIGHT_COUNT];   // rgb colour * intensity
#endif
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
#if LIGHT_COUNT > 0
  for (int i = 0; i < LIGHT_COUNT; ++i) {
    vec3 toLight = uLightPosition[i].xyz - vWorldPosition;
    bool directional = uLightPosition[i].w == 0.0;
    vec3 l = directional ? -uLightDirection[i].xyz : normalize(toLight);
    float att = directional ? 1.0 : 1.0 / max(dot(toLight, toLight), 1e-8);
    d += uLightRadiance[i].rgb * att * max(0.0, dot(n, l)) / PI;
  }
#endif
  vec4 a = uBaseColorFactor * texture(uBaseColorTexture, vUv0);
  outColor = vec4(a.rgb * d, 1.0);
}
