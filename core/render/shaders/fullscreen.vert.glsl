#version 450 core
// The vertex stage of every full-viewport pass (core/render/passes/fullscreen_pass.h): one
// triangle, three vertices and no attributes, whose clipped part is the whole viewport at depth 0.
void main() {
  // One triangle whose clipped part is the whole viewport; z = 0 is depth 0, the far plane.
  const vec2 corners[3] = vec2[](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
  gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
}
