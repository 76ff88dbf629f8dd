#version 450 core
// One pass of the gloss filter's separable Gaussian along uDirection
// (core/render/passes/gloss_blur.h). The width at a texel comes from the map's depth there: the
// reflected point P in the map view's space, the distance along the ray from the mirror plane to P
// against the ray's whole length, times the lobe's sigma in texels. Taps stay inside uRect (the
// map's valid texels).
layout(binding = 0) uniform sampler2D uSource;  // colour to blur, linear filter
layout(binding = 1) uniform sampler2D uDepth;   // the map's depth (reversed Z, 0 = infinity)
uniform mat4 uInverseProjection;
uniform vec4 uMirrorPlane;     // the mirror plane in the map view's space
uniform float uSigmaTexels;    // the lobe's sigma in texels at ratio 1
uniform vec2 uDirection;       // (1, 0) or (0, 1)
uniform vec4 uRect;            // x0, y0, x1, y1: the valid texels
uniform vec2 uSourceScale;     // 1 / the source texture's size
uniform vec4 uGrid;            // the view's grid: offset from map texels (xy), size (zw)
layout(location = 0) out vec4 outColor;

const int kTaps = 9;            // each side
const float kMaxSigma = 64.0;   // texels

// PLANAR: a planar reflector's map, whose texels lie at their own distances behind the mirror;
// otherwise every texel as if at infinity (ratio 1).
float sigmaAt(ivec2 p) {
#if !PLANAR
  return min(uSigmaTexels, kMaxSigma);
#else
  float depth = texelFetch(uDepth, p, 0).r;
  if (depth <= 0.0) return min(uSigmaTexels, kMaxSigma);  // at infinity: all of it behind
  vec2 ndc = (vec2(p) + uGrid.xy + 0.5) / uGrid.zw * 2.0 - 1.0;
  vec4 v = uInverseProjection * vec4(ndc, depth, 1.0);
  vec3 point = v.xyz / v.w;
  float len = length(point);
  if (!(len > 0.0)) return 0.0;
  float along = dot(uMirrorPlane.xyz, point / len);
  float toPlane = abs(along) > 1e-12 ? -uMirrorPlane.w / along : 0.0;
  float behind = clamp(len - toPlane, 0.0, len);
  return min(uSigmaTexels * behind / len, kMaxSigma);
#endif
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float sigma = sigmaAt(p);
  if (sigma < 0.25) {  // under a quarter texel: the Gaussian is a copy
    outColor = texelFetch(uSource, p, 0);
    return;
  }
  float spacing = max(3.0 * sigma / float(kTaps), 1.0);
  vec2 lo = uRect.xy + 0.5;
  vec2 hi = uRect.zw - 0.5;
  // The weights exp(-0.5 (i spacing / sigma)^2) by recurrence (w_i = w_(i-1) g_(i-1), g_i =
  // g_(i-1) c), two exponentials instead of one per tap; taps beyond 4 sigma (weights under
  // 3e-4, under 1e-5 of the sum) are left out, so a narrow lobe reads only the texels it needs.
  float a = spacing * spacing / (sigma * sigma);
  float g = exp(-0.5 * a);
  float c = g * g;
  int taps = min(kTaps, int(ceil(4.0 * sigma / spacing)));
  vec4 sum = texture(uSource, clamp(gl_FragCoord.xy, lo, hi) * uSourceScale);
  float weights = 1.0;
  float w = 1.0;
  for (int i = 1; i <= taps; ++i) {
    w *= g;
    g *= c;
    vec2 offset = uDirection * (float(i) * spacing);
    sum += w * (texture(uSource, clamp(gl_FragCoord.xy + offset, lo, hi) * uSourceScale) +
                texture(uSource, clamp(gl_FragCoord.xy - offset, lo, hi) * uSourceScale));
    weights += 2.0 * w;
  }
  outColor = sum / weights;
}
