#version 450 core
// The overlay's fragment stage. It samples a 2D texture (the atlas holds white texels with
// coverage in alpha), or with CUBE_FACE one face of a cube map: the uv is the face's (s, t),
// turned into the direction that GL's cube map selection (OpenGL 4.5 table 8.19) maps back to
// that face and texel. The two are separate programs: a software rasterizer would pay for
// both lookups on every pixel of text if a uniform chose.
#if CUBE_FACE
layout(binding = 1) uniform samplerCube uTextureCube;
uniform int uFace;
#else
layout(binding = 0) uniform sampler2D uTexture2D;
#endif
uniform int uIgnoreAlpha;
uniform int uLinearToSrgb;
uniform int uAlphaAsGrey;
in vec2 vUv;
in vec4 vColor;
layout(location = 0) out vec4 fragColor;

#if CUBE_FACE
vec3 faceDirection(int face, vec2 uv) {
  vec2 c = uv * 2.0 - 1.0;  // (sc, tc) before the divide by |major axis|
  if (face == 0) return vec3(1.0, -c.y, -c.x);
  if (face == 1) return vec3(-1.0, -c.y, c.x);
  if (face == 2) return vec3(c.x, 1.0, c.y);
  if (face == 3) return vec3(c.x, -1.0, -c.y);
  if (face == 4) return vec3(c.x, -c.y, 1.0);
  return vec3(-c.x, -c.y, -1.0);
}
#endif

vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
#if CUBE_FACE
  vec4 t = texture(uTextureCube, faceDirection(uFace, vUv));
#else
  vec4 t = texture(uTexture2D, vUv);
#endif
  if (uAlphaAsGrey != 0) t = vec4(vec3(t.a), 1.0);
  if (uIgnoreAlpha != 0) t.a = 1.0;
  if (uLinearToSrgb != 0) t.rgb = linearToSrgb(t.rgb);
  fragColor = vColor * t;
}
