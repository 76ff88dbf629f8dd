#version 450 core
// Ball sphere maps only (BALL; core/render/curved/ball_map.h): drops the tessellated triangles
// whose image is not the straight triangle the rasterizer would fill. The ball maps the single
// direction +Z onto the whole rim circle, so a triangle that passes close to it has vertices
// at far-apart azimuths near the rim, and its straight image would cut across the disk. The
// tessellation control stage splits edges by exactly this error, but at most 64 times: what is
// still bent by more than DROP_TEXELS texels after that lies next to the rim (directions the
// reflector barely shows, past its silhouette) and is left out rather than smeared over the
// disk. Triangles are not clipped exactly: gl_ClipDistance[1] already removes the cone around
// +Z, this stage only rejects whole ones.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

uniform mat4 uView;
uniform float uTessTexelsPerUnit;  // texels per unit of q

in gl_PerVertex {
  vec4 gl_Position;
  float gl_ClipDistance[2];
} gl_in[];
out gl_PerVertex {
  vec4 gl_Position;
  float gl_ClipDistance[2];
};
in vec3 teWorldPosition[];
in vec3 teWorldNormal[];
in vec2 teUv0[];
in vec2 teUv1[];
in vec4 teColor[];
out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec2 vUv0;
out vec2 vUv1;
out vec4 vColor;

// |p| - z without its cancellation towards +Z (ball_map.cpp ballDisk).
float ballAway(vec3 p, float d) { return p.z > 0.0 ? dot(p.xy, p.xy) / (d + p.z) : d - p.z; }

// ball_map.h ballDisk.
vec2 ballDisk(vec3 p) {
  float d = length(p);
  return p.xy / sqrt(max(2.0 * d * ballAway(p, d), 1e-12 * d * d + 1e-30));
}

// Does the edge a-b (view space) project within DROP_TEXELS of its straight image? Probed at
// 1/4, 1/2 and 3/4, as the tessellation control stage measures it.
bool straight(vec3 a, vec3 b) {
  vec2 qa = ballDisk(a), qb = ballDisk(b);
  float error = 0.0;
  for (int i = 1; i <= 3; ++i) {
    float t = 0.25 * float(i);
    error = max(error, length(ballDisk(mix(a, b, t)) - mix(qa, qb, t)));
  }
  return error * uTessTexelsPerUnit <= DROP_TEXELS;
}

void main() {
  vec3 p0 = (uView * vec4(teWorldPosition[0], 1.0)).xyz;
  vec3 p1 = (uView * vec4(teWorldPosition[1], 1.0)).xyz;
  vec3 p2 = (uView * vec4(teWorldPosition[2], 1.0)).xyz;
  if (!straight(p0, p1) || !straight(p1, p2) || !straight(p2, p0)) return;
  for (int i = 0; i < 3; ++i) {
    gl_Position = gl_in[i].gl_Position;
    gl_ClipDistance[0] = gl_in[i].gl_ClipDistance[0];
    gl_ClipDistance[1] = gl_in[i].gl_ClipDistance[1];
    vWorldPosition = teWorldPosition[i];
    vWorldNormal = teWorldNormal[i];
    vUv0 = teUv0[i];
    vUv1 = teUv1[i];
    vColor = teColor[i];
    EmitVertex();
  }
  EndPrimitive();
}
