// ReflectionMaps: the textures a SceneRenderer frame drew its reflections from, typed and
// described, so that a viewer can show them without knowing the renderer's members or
// debug labels. Depends on core/gl; includes no GL header.
#pragma once

#include <vector>

#include "core/gl/cube_texture.h"
#include "core/gl/texture.h"

namespace specula {

// What a reflection map's texture holds.
enum class ReflectionMapKind {
  // Reflection tracing: the map of recursion level `level`, into which every reflection seen in
  // a level-`level` view is rendered just before its reflector is drawn; reused through the
  // frame, so after it the map holds the last such reflection (tree node `node`). With the
  // view-dependent curved method a curved reflector's view is a node too, and its sphere map is
  // rendered into the same level map (`sphereMap`).
  PlanarLevel,
  // The traditional method: the reflection of tree node `node`, generated before the main view.
  Traditional,
  // The view-independent curved method: buffer `buffer` (0 or 1) of the double-buffered
  // environment map of curved reflector `object`: a cube map (faces +X -X +Y -Y +Z -Z) ...
  EnvCube,
  // ... or both dual-paraboloid halves side by side in one 2N x N texture.
  EnvParaboloid,
};

struct ReflectionMap {
  ReflectionMapKind kind = ReflectionMapKind::PlanarLevel;
  const gl::Texture* texture = nullptr;   // every kind but EnvCube: RGBA16F, row 0 at the bottom
  const gl::CubeTexture* cube = nullptr;  // EnvCube only
  int width = 0;   // texels; EnvCube: a face's size
  int height = 0;
  int level = -1;  // PlanarLevel: the recursion level of the views whose reflections it holds
  int node = -1;   // PlanarLevel (last drawn), Traditional: a ReflectionTree node; -1 = none
  // PlanarLevel with SceneRenderer::setMapsInspected: `texture` holds the level's last
  // reflection that shows on the screen (`node`, -1: none did), and the map only this
  // frame's reflections; lastNode is the one drawn into the map last (the same with culling).
  int lastNode = -1;
  bool sphereMap = false;  // PlanarLevel: `node` is a curved reflector's view-dependent sphere map
  int object = -1;  // EnvCube, EnvParaboloid: the reflector's Scene::objects index
  int buffer = -1;  // EnvCube, EnvParaboloid: 0 or 1
  // EnvCube, EnvParaboloid: the buffer the frame's views looked up (its last complete map);
  // the other one is being built or holds the generation before.
  bool looked = false;
  // Whether the last draw() rendered into it: always for planar maps (redrawn every frame);
  // EnvCube, EnvParaboloid: some of its faces, else it is reused from an earlier frame.
  bool drawnThisFrame = true;
};

// The maps of the last SceneRenderer::draw(). Pointers are valid until the next draw() (or the
// renderer's destruction); empty lists where the method has no such maps (stencil: none at
// all; the traced curved method: no environment maps).
struct ReflectionMaps {
  const gl::Texture* frameColor = nullptr;  // the frame's RGBA32F colour, width x height
  std::vector<ReflectionMap> planar;  // PlanarLevel by level, or Traditional in generation order
  std::vector<ReflectionMap> environment;  // by object index, then buffer 0 and 1
  // The node SceneRenderer::selectNode() asked for, resolved in this frame's tree (-1: none or
  // not rendered), and the map its reflector sampled: reflection tracing: a copy of its
  // level's map taken right after it was drawn (kind PlanarLevel, `node` = selectedNode);
  // traditional: its own texture. texture = null where there is none (stencil, a curved
  // reflector's environment map, not rendered).
  int selectedNode = -1;
  ReflectionMap selected;
};

}  // namespace specula
