// How a curved reflector's environment map is looked up (EnvCorrection): what the settings
// ask for, or, under EnvCorrection::Auto, what the geometry around the reflector needs. A map
// is rendered from one point, the reflector's centre, and looked up from every point of the
// reflector: the lookup by direction alone is off by up to the reflector's radius over the
// distance of what it shows, so it is exact only for a far environment. The plan and the cube
// maps decide through chooseCorrection() alone, so `specula info` says what a frame does.
// Pure CPU, no GL.
#pragma once

#include <string>

#include "core/render/frame/render_settings.h"
#include "core/scene/scene.h"

namespace specula {

struct CorrectionChoice {
  EnvCorrection correction = EnvCorrection::Off;  // never Auto
  // Why, for a user: "proxy box", "floor within 0.4 radii", "nearest geometry 240 radii away
  // (under a texel of parallax)", "set: distance".
  std::string reason;
  // The gap from the reflector's bounding sphere to the nearest triangle of any other object,
  // in radii (0 when it reaches into the sphere); infinity when the reflector is alone.
  float nearestRadii = 0.0f;
};

// The lookup of curved reflector `object` (an index into scene.objects) at the scene's current
// time, for maps of `envSize` texels per face in parameterization `map`. Costs the triangles
// of the objects whose bounds are nearer than the nearest surface: computed with the plan
// (when the scene or the settings change), not per frame.
//  - Off, Distance: as asked.
//  - Box: the proxy box where the reflector has one, else Distance.
//  - Auto: Box where it has a proxy box; else Off where the nearest other geometry is so far
//    that looking up by direction is off by less than one texel of the map (the radius over
//    its distance below the texel's angle); else Distance.
CorrectionChoice chooseCorrection(const Scene& scene, int object, EnvCorrection requested,
                                  int envSize, EnvMap map);

// The name a user knows `o` by: its node's, else its mesh's.
std::string objectName(const Scene& scene, const Object& o);

// Radians per texel at a map's base level: a cube face spans pi/2 over N texels; a paraboloid
// half about 3/N (2/N at the rim, 4/N at the pole).
float envTexelAngle(int envSize, EnvMap map);

// The world-space bounding sphere of `o` (the centre its environment map is rendered from).
void objectBoundingSphere(const Scene& scene, const Object& o, glm::vec3& centre, float& radius);

}  // namespace specula
