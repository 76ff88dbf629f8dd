#version 450 core
// The overlay's vertex stage (ui/gl/gl_renderer.h): logical pixels to clip space.
layout(location = 0) in vec2 aPos;    // logical pixels, y down
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec4 aColor;  // normalised RGBA8
uniform vec4 uTransform;              // xy: scale to clip space, zw: offset
out vec2 vUv;
out vec4 vColor;
void main() {
  vUv = aUv;
  vColor = aColor;
  gl_Position = vec4(aPos * uTransform.xy + uTransform.zw, 0.0, 1.0);
}
