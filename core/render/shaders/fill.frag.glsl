#version 450 core
// A flat colour: the stencil reflections clear colour and depth inside a mask with it.
uniform vec4 uColor;
layout(location = 0) out vec4 outColor;
void main() { outColor = uColor; }
