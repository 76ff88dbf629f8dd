// Traced reflections of curved reflectors (LOOKUP 7 of forward.frag.glsl, which includes this
// file after its lighting section): the mirror ray of each fragment is traced through the scene
// in a two-level BVH (core/trace/bvh.h) held in buffers (TracedReflections,
// core/render/curved/traced_reflections.h), and every hit is shaded by core/SHADING.md as the
// reference tracer shades it (core/reference/reference_tracer.cpp): the same lighting, texture
// filtering (texels decoded here, ray cones for the level of detail), normals, offsets and
// recursion. Needs from the includer: PI, uAmbient, diffuseLighting(x, n) (DIFFUSE is on for LOOKUP
// 7).
//
// Macros: TRACE_GLOSSY  some reflector the scene traces is glossy: uTraceSamples paths, each
//                       taking one lobe sample at every glossy hit (the reference averages
//                       as many samples per glossy hit; the same expectation);
//         TRACE_CONES   some texture needs a level of detail (minification differs from
//                       magnification): rays carry cones (core/SHADING.md "Texture filtering").
//                       On with TRACE_GLOSSY: a lobe narrower than the ray's cone is not
//                       sampled (traceBounce).
#if TRACE_GLOSSY
#undef TRACE_CONES
#define TRACE_CONES 1
#endif
//
// Sections: buffers · textures · traversal · shading a hit · the traced path.

// ---- Buffers (TraceBuffers in traced_reflections.h; the C++ structs mirror these) ----------
// What the traversal and the shading of hits read at per-pixel indices comes through buffer
// images and buffer textures (read-only views of the buffers, floats as their bits): on
// llvmpipe an image load is a vector gather, a texel fetch a little more (both about 4x cheaper
// than a storage-buffer load at such an index, which loops over the lanes). Six images
// (GL 4.5 promises a fragment shader eight) hold what the traversal and every hit read; the
// materials and texture levels are texel fetches; the counters are a storage buffer.
vec4 traceBits(uvec4 texel) { return uintBitsToFloat(texel); }

struct TraceNode {
  vec3 lo;
  uint first;  // inner: left child (right = first + 1); leaf: at the top level its one
               // instance, in the meshes' trees its first slot of uTraceLeaves
  vec3 hi;
  uint count;  // 0 inner; else the leaf's slots
};
// The top level over instances at [0, uTraceTopNodes), then every mesh's tree; `first` of
// every node is absolute.
// Two texels a node: (lo, first), (hi, count).
layout(binding = 0, rgba32ui) readonly uniform uimageBuffer uTraceNodes;
TraceNode traceNodeAt(uint i) {
  uvec4 a = imageLoad(uTraceNodes, int(2u * i));
  uvec4 b = imageLoad(uTraceNodes, int(2u * i + 1u));
  return TraceNode(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b.xyz), b.w);
}

struct TraceInstance {
  mat4 world;         // local -> world
  mat4 inverseWorld;  // world -> local
  mat4 normalMatrix;  // inverse-transpose of mat3(world) (upper 3x3)
  vec4 tint;          // rgb Object::tint; w r (0 for objects that do not reflect)
  vec4 plane;         // planar reflectors: xyz Object::planeNormal, w planeDistance
  uint root;          // the mesh's root as a node reference (traceRef)
  uint firstTriangle; // the mesh's triangle 0 in traceTriangles (gl_PrimitiveID's base)
  uint material;      // index into uTraceMaterials
  uint flags;         // TRACE_PLANAR | TRACE_CURVED | TRACE_DOUBLE_SIDED | TRACE_UNLIT
  float roughness;    // Object::roughness
  float winding;      // sign(det(mat3(world)))
  uint object;        // Scene::objects index
  uint pad;
};
const uint TRACE_PLANAR = 1u;
const uint TRACE_CURVED = 2u;
const uint TRACE_DOUBLE_SIDED = 4u;
const uint TRACE_UNLIT = 8u;
// A single-sided convex mesh (every vertex on or behind every triangle's plane): a ray leaving
// its surface (offset to the side it leaves, traceOffset) can never hit its front faces again,
// so its own tree is skipped (core/render/curved/traced_reflections.cpp convexity).
const uint TRACE_CONVEX = 16u;
// 16 texels an instance, the std430 record's vec4s in order (unused fields are not fetched:
// the compiler drops image loads whose results are never read).
layout(binding = 2, rgba32ui) readonly uniform uimageBuffer uTraceInstances;
const int TRACE_INSTANCE_TEXELS = 16;
vec4 traceInstanceTexel(uint i, int k) {
  return traceBits(imageLoad(uTraceInstances, int(i) * TRACE_INSTANCE_TEXELS + k));
}
mat4 traceInstanceMatrix(uint i, int k) {
  return mat4(traceInstanceTexel(i, k), traceInstanceTexel(i, k + 1), traceInstanceTexel(i, k + 2),
              traceInstanceTexel(i, k + 3));
}
TraceInstance traceInstanceAt(uint i) {
  uvec4 refs = imageLoad(uTraceInstances, int(i) * TRACE_INSTANCE_TEXELS + 14);
  uvec4 last = imageLoad(uTraceInstances, int(i) * TRACE_INSTANCE_TEXELS + 15);
  return TraceInstance(traceInstanceMatrix(i, 0), traceInstanceMatrix(i, 4),
                       traceInstanceMatrix(i, 8), traceInstanceTexel(i, 12),
                       traceInstanceTexel(i, 13), refs.x, refs.y, refs.z, refs.w,
                       uintBitsToFloat(last.x), uintBitsToFloat(last.y), last.z, last.w);
}

struct TraceVertex {
  vec4 position;  // xyz local
  vec4 normal;    // xyz local, as in the mesh
  vec4 uv;        // xy uv0, zw uv1 (0 where the mesh has none)
  vec4 color;     // COLOR_0 (1 where the mesh has none)
};
// Four texels a vertex.
layout(binding = 3, rgba32ui) readonly uniform uimageBuffer uTraceVertices;
TraceVertex traceVertexAt(uint i) {
  int k = 4 * int(i);
  return TraceVertex(traceBits(imageLoad(uTraceVertices, k)),
                     traceBits(imageLoad(uTraceVertices, k + 1)),
                     traceBits(imageLoad(uTraceVertices, k + 2)),
                     traceBits(imageLoad(uTraceVertices, k + 3)));
}
// xyz: absolute vertex indices of one triangle, in the mesh's order.
layout(binding = 4, rgba32ui) readonly uniform uimageBuffer uTraceTriangles;
uvec4 traceTriangleAt(uint i) { return imageLoad(uTraceTriangles, int(i)); }
// The meshes' leaf slots (behind slot 0, zeros: a degenerate triangle), each with its
// triangle's local corners: (a, triangle), (b, 0), (c, 0), three texels a slot, so that a
// leaf's test reads no index before its positions.
layout(binding = 1, rgba32ui) readonly uniform uimageBuffer uTraceLeaves;

struct TraceTexture {
  vec4 row0;      // KHR_texture_transform: uv' = (dot(row0.xyz, (uv, 1)), dot(row1.xyz, (uv, 1)))
  vec4 row1;
  int level;      // the image's level 0 in uTraceLevels; -1: no texture (white)
  int levels;     // its levels (1 without a mip chain)
  int texCoord;   // 0 uv0, 1 uv1
  int wrapS;      // 0 repeat, 1 clamp to edge, 2 mirrored repeat
  int wrapT;
  int magFilter;  // 0 nearest, 1 linear
  int minFilter;  // 0 nearest, 1 linear (within a level)
  int mipmap;     // 0 none, 1 nearest, 2 linear (between levels)
};
struct TraceMaterial {
  vec4 baseColor;  // baseColorFactor
  vec4 emissive;   // rgb emissiveFactor * emissiveStrength
  TraceTexture baseColorTexture;
  TraceTexture emissiveTexture;
};
// Ten texels a material: the colours, then each texture's row0, row1, (level, levels,
// texCoord, wrapS), (wrapT, magFilter, minFilter, mipmap).
layout(binding = 5) uniform usamplerBuffer uTraceMaterials;
TraceTexture traceTextureAt(int k) {
  ivec4 a = ivec4(texelFetch(uTraceMaterials, k + 2)), b = ivec4(texelFetch(uTraceMaterials, k + 3));
  return TraceTexture(traceBits(texelFetch(uTraceMaterials, k)),
                      traceBits(texelFetch(uTraceMaterials, k + 1)), a.x, a.y, a.z, a.w, b.x, b.y,
                      b.z, b.w);
}
TraceMaterial traceMaterialAt(uint i) {
  int k = 10 * int(i);
  return TraceMaterial(traceBits(texelFetch(uTraceMaterials, k)),
                       traceBits(texelFetch(uTraceMaterials, k + 1)), traceTextureAt(k + 2),
                       traceTextureAt(k + 6));
}
struct TraceLevel {
  uint offset;  // first texel in uTraceTexels
  int width;
  int height;
  int pad;
};
layout(binding = 6) uniform usamplerBuffer uTraceLevels;
TraceLevel traceLevelAt(int i) {
  uvec4 t = texelFetch(uTraceLevels, i);
  return TraceLevel(t.x, int(t.y), int(t.z), int(t.w));
}
// Texels decoded to linear light as the reference holds them (RGBA16 unorm: within 2^-17),
// rows from t = 0, every level of every image.
layout(binding = 5, rgba16) readonly uniform imageBuffer uTraceTexels;
// Rays traced per bounce level (index 0: rays leaving a level-0 view's reflector, i.e. the
// reflection's level 1), cleared every frame.
layout(std430, binding = 9) buffer TraceCounters { uint traceRays[]; };
const int TRACE_COUNTED_LEVELS = 16;

uniform int uTraceTopNodes;     // 0: nothing to hit
uniform int uTraceDepth;        // reflections the first traced hit may still make
uniform int uTraceLevel;        // the first traced ray's level - 1 (the view's level)
uniform vec3 uTraceBackground;  // Scene::background
uniform float uTraceSceneRadius;
uniform int uTraceSamples;      // TRACE_GLOSSY: paths per fragment
uniform float uTraceRoughness;  // this fragment's reflector's roughness
uniform int uTraceInstance;     // this fragment's object in traceInstances
// This object's triangle 0 in traceTriangles (its triangle is that + gl_PrimitiveID), or -1
// where the mesh is drawn simplified (LOD): then its plane comes from the derivatives.
uniform int uTraceFirstTriangle;
// The view's cone (TRACE_CONES): xyz its forward axis (world; mirrored views: mirrored), w the
// spread of one pixel on that axis, atan(2 tan(yfov / 2) / height); 0 for orthographic views,
// whose width is uTraceConeWidth.
uniform vec4 uTraceCone;
uniform float uTraceConeWidth;

const float TRACE_INF = 3.4e38;
const int TRACE_STACK = 32;  // kBvhMaxDepth

// ---- Textures: core/trace/texture_sampling.cpp line for line ---------------------------

int traceWrap(int i, int n, int mode) {
  if (mode == 1) return clamp(i, 0, n - 1);
  float period = mode == 2 ? float(2 * n) : float(n);
  int m = int(mod(float(i), period));
  return mode == 2 && m >= n ? 2 * n - 1 - m : m;
}

// One texel, decoded on upload (decoding sRGB here cost 40 % of a trace on llvmpipe with a pow
// per channel, and about a tenth of paper (b)'s traced frame with a table).
vec4 traceTexel(TraceLevel level, int x, int y) {
  return imageLoad(uTraceTexels, int(level.offset) + y * level.width + x);
}

vec4 traceSampleLevel(TraceTexture tex, int index, vec2 uv, int filterMode) {
  TraceLevel level = traceLevelAt(index);
  if (filterMode == 0) {
    return traceTexel(level, traceWrap(int(floor(uv.x * float(level.width))), level.width, tex.wrapS),
                      traceWrap(int(floor(uv.y * float(level.height))), level.height, tex.wrapT));
  }
  vec2 f = uv * vec2(level.width, level.height) - 0.5;
  vec2 f0 = floor(f);
  vec2 a = f - f0;
  int x0 = int(f0.x), y0 = int(f0.y);
  int xa = traceWrap(x0, level.width, tex.wrapS), xb = traceWrap(x0 + 1, level.width, tex.wrapS);
  int ya = traceWrap(y0, level.height, tex.wrapT), yb = traceWrap(y0 + 1, level.height, tex.wrapT);
  vec4 top = mix(traceTexel(level, xa, ya), traceTexel(level, xb, ya), a.x);
  vec4 bottom = mix(traceTexel(level, xa, yb), traceTexel(level, xb, yb), a.x);
  return mix(top, bottom, a.y);
}

// GL 4.5 section 8.14 with GL's lambda (NaN or <= 0 magnifies).
// The levels and the filter are chosen first and traceSampleLevel has one call site (each
// inlined copy of the bilinear fetch is a few hundred instructions on llvmpipe).
vec4 traceSample(TraceTexture tex, vec2 uv, float lambda) {
  int filterMode = tex.minFilter;
  int first = tex.level, second = -1;  // the level, and the next one where levels blend
  float blend = 0.0;
  int q = tex.levels - 1;
  if (!(lambda > 0.0)) {
    filterMode = tex.magFilter;
  } else if (tex.mipmap == 0 || q == 0) {
  } else if (tex.mipmap == 1) {
    first += lambda <= 0.5 ? 0 : min(q, int(ceil(lambda + 0.5)) - 1);
  } else if (lambda >= float(q)) {
    first += q;
  } else {
    float d1 = floor(lambda);
    first += int(d1);
    second = first + 1;
    blend = lambda - d1;
  }
  vec4 colour = vec4(0.0);
  for (int k = 0; k < 2; ++k) {
    vec4 c = traceSampleLevel(tex, k == 0 ? first : second, uv, filterMode);
    colour = k == 0 ? c : mix(colour, c, blend);
    if (second < 0) break;
  }
  return colour;
}

// ---- Traversal ----------------------------------------------------------------------------
struct TraceHit {
  float t;        // along the world ray (unnormalised local directions keep t)
  float u, v;     // barycentrics of the triangle's vertices 1 and 2
  uint triangle;  // absolute index into traceTriangles
  uint instance;  // index into traceInstances
};

// 1 / d with zero components replaced by a tiny signed value: no 0 * inf NaN in the slabs.
vec3 traceInverse(vec3 d) {
  vec3 safe = mix(d, vec3(1e-30), lessThan(abs(d), vec3(1e-30)));
  return 1.0 / safe;
}

// The entry distance of the ray into a box, or TRACE_INF when it misses before tmax.
float traceBox(vec3 o, vec3 inv, vec3 lo, vec3 hi, float tmax) {
  vec3 t0 = (lo - o) * inv, t1 = (hi - o) * inv;
  vec3 tn = min(t0, t1), tf = max(t0, t1);
  float enter = max(max(tn.x, tn.y), max(tn.z, 0.0));
  float exit = min(min(tf.x, tf.y), min(tf.z, tmax)) * 1.0000004;  // a few ulps of slack
  return enter <= exit ? enter : TRACE_INF;
}

// Moller-Trumbore grouped around the face normal, as core/trace/bvh.cpp intersectTriangle:
// det = -d . n is exactly 0 for a repeated vertex or parallel edges (`precise`: no fused
// multiply-add brings a residue back). cull: only front faces (det > 0: counter-clockwise seen
// from the ray's origin in the mesh's local space, the front face of core/SHADING.md for any
// world matrix, whose determinant scales both sides alike).
// `slot`: the leaf slot (uTraceLeaves) of the triangle, whose index comes back in `triangle`.
bool traceTriangle(vec3 o, vec3 d, uint slot, bool cull, float tmax, out vec3 tuv,
                   out uint triangle) {
  uvec4 first = imageLoad(uTraceLeaves, int(3u * slot));
  triangle = first.w;
  vec3 a = uintBitsToFloat(first.xyz);
  vec3 e1 = uintBitsToFloat(imageLoad(uTraceLeaves, int(3u * slot + 1u)).xyz) - a;
  vec3 e2 = uintBitsToFloat(imageLoad(uTraceLeaves, int(3u * slot + 2u)).xyz) - a;
  precise vec3 n = cross(e1, e2);
  precise float det = -dot(d, n);
  if (cull ? !(det > 0.0) : !(abs(det) > 0.0)) return false;
  float inv = 1.0 / det;
  vec3 ao = o - a;
  vec3 dao = cross(ao, d);
  float u = dot(e2, dao) * inv;
  float v = -dot(e1, dao) * inv;
  float t = dot(ao, n) * inv;
  if (!(u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 0.0 && t < tmax)) return false;
  tuv = vec3(t, u, v);
  return true;
}

// The walks hold a node as a reference, first << 3 | count of its record (kBvhMaxLeaf < 8), taken
// from its parent's fetch: a leaf's slots are known without fetching the leaf, and an inner
// node's visit fetches only its two children (adjacent records), whose boxes it tests.
const uint TRACE_COUNT_BITS = 3u;  // kTraceCountBits
const uint TRACE_COUNT_MASK = (1u << TRACE_COUNT_BITS) - 1u;
uint traceRef(TraceNode n) { return (n.first << TRACE_COUNT_BITS) | n.count; }

// The children of the inner node whose children start at `first` that the ray enters before
// tmax: the nearer one in `near`, the other in `far`, `both` when it is entered too; false when
// neither is. Both walks share it; the stack stays in each walk (passed to a function, it would
// be copied: 3x slower here).
bool traceChildren(vec3 o, vec3 inv, float tmax, uint first, out uint near, out uint far,
                   out bool both) {
  TraceNode c0 = traceNodeAt(first), c1 = traceNodeAt(first + 1u);
  float t0 = traceBox(o, inv, c0.lo, c0.hi, tmax);
  float t1 = traceBox(o, inv, c1.lo, c1.hi, tmax);
  bool firstNear = t0 <= t1;
  near = firstNear ? traceRef(c0) : traceRef(c1);
  far = firstNear ? traceRef(c1) : traceRef(c0);
  both = max(t0, t1) < TRACE_INF;
  return min(t0, t1) < TRACE_INF;
}

// The walks' stacks: the newest TRACE_HELD entries in variables (s0 the top), older ones in
// memory. On llvmpipe an array indexed per lane is a scalar store or load per lane; shifting
// the held entries is a few vector selects, and memory is touched only by walks with more than
// TRACE_HELD pending subtrees. At most TRACE_STACK entries are kept (kBvhMaxDepth: no walk
// needs more).
const int TRACE_HELD = 4;
#define TRACE_STACK_DECLARE                                  \
  uint stack[TRACE_STACK - TRACE_HELD];                      \
  uint s0 = 0u, s1 = 0u, s2 = 0u, s3 = 0u;                   \
  int top = 0
#define TRACE_PUSH(entry)                                    \
  if (top < TRACE_STACK) {                                   \
    if (top >= TRACE_HELD) stack[top - TRACE_HELD] = s3;     \
    s3 = s2;                                                 \
    s2 = s1;                                                 \
    s1 = s0;                                                 \
    s0 = (entry);                                            \
    ++top;                                                   \
  }
#define TRACE_POP(out)                                       \
  out = s0;                                                  \
  s0 = s1;                                                   \
  s1 = s2;                                                   \
  s2 = s3;                                                   \
  --top;                                                     \
  if (top >= TRACE_HELD) s3 = stack[top - TRACE_HELD]

// Both walks are "while-while" loops (Aila and Laine 2009): the inner nodes on the way to the
// next leaf are walked in a loop of their own, so that a SIMD group of fragments tests leaves
// together rather than each iteration paying for a box test and a leaf test where its lanes
// differ. TRACE_DESCEND moves `node` (with TRACE_STACK_DECLARE, o, inv and hit in scope) down to the
// next leaf entered before hit.t, nearer child first, and runs `exhausted` when the walk is over.
#define TRACE_DESCEND(exhausted)                                      \
  while ((node & TRACE_COUNT_MASK) == 0u) {                           \
    uint near, far;                                                   \
    bool both;                                                        \
    if (traceChildren(o, inv, hit.t, node >> TRACE_COUNT_BITS, near, far, both)) { \
      if (both) TRACE_PUSH(far);                                      \
      node = near;                                                    \
    } else if (top > 0) {                                             \
      TRACE_POP(node);                                                \
    } else {                                                          \
      top = -1;                                                       \
      break;                                                          \
    }                                                                 \
  }                                                                   \
  if (top < 0) exhausted

// The nearest hit in one instance's mesh, nearer than hit.t.
void traceInstance(uint instance, vec3 worldOrigin, vec3 worldDir, inout TraceHit hit) {
  TraceInstance record = traceInstanceAt(instance);
  mat4 toLocal = record.inverseWorld;
  vec3 o = (toLocal * vec4(worldOrigin, 1.0)).xyz;
  vec3 d = mat3(toLocal) * worldDir;
  vec3 inv = traceInverse(d);
  bool cull = (record.flags & TRACE_DOUBLE_SIDED) == 0u;
  TRACE_STACK_DECLARE;
  // The instance's world box was entered (traceNearest): the walk starts at the root's
  // children.
  uint node = record.root;
  for (;;) {
    TRACE_DESCEND(return);
    uint first = node >> TRACE_COUNT_BITS, count = node & TRACE_COUNT_MASK;
    for (uint k = 0u; k < count; ++k) {
      uint triangle;
      vec3 tuv;
      if (traceTriangle(o, d, first + k, cull, hit.t, tuv, triangle))
        hit = TraceHit(tuv.x, tuv.y, tuv.z, triangle, instance);
    }
    if (top == 0) return;
    TRACE_POP(node);
  }
}

// The nearest front-facing (or double-sided) hit of the world ray o + t d, t in (0, inf).
// `from`: the instance the ray leaves, skipped when it is convex (TRACE_CONVEX); else ~0u.
bool traceNearest(vec3 o, vec3 d, uint from, out TraceHit hit) {
  uint skip = from != ~0u && (traceInstanceAt(from).flags & TRACE_CONVEX) != 0u ? from : ~0u;
  hit = TraceHit(TRACE_INF, 0.0, 0.0, 0u, 0u);
  if (uTraceTopNodes == 0) return false;
  vec3 inv = traceInverse(d);
  TRACE_STACK_DECLARE;
  TraceNode root = traceNodeAt(0u);
  if (traceBox(o, inv, root.lo, root.hi, TRACE_INF) == TRACE_INF) return false;
  uint node = traceRef(root);
  for (;;) {
    // A leaf is one instance, whose box (the leaf's) was entered where its parent was visited.
    TRACE_DESCEND(break);
    uint instance = node >> TRACE_COUNT_BITS;
    if (instance != skip) traceInstance(instance, o, d, hit);
    if (top == 0) break;
    TRACE_POP(node);
  }
  return hit.t < TRACE_INF;
}

// ---- Shading a hit (ReferenceTracer::Impl::shade) ------------------------------------------
// What a hit passes on to the next bounce.
struct TraceSurface {
  vec3 radiance;     // E + (1 - r) A D, or A (unlit)
  vec3 factor;       // r * tint * A: the weight of what it reflects; 0 when it does not
  vec3 mirror;       // the normal it mirrors about (plane normal or shading normal)
  vec3 offsetNormal; // unit geometric normal (the origin's offset)
  vec3 position;
  float roughness;
  float curvature;   // TRACE_CONES: of the curved reflector's triangle (else 0)
};

// The corners of a triangle of an instance: world positions, and the vertices' local normals,
// uvs and colours. Each vertex is fetched once for everything a hit needs of it.
struct TraceCorners {
  vec3 p[3];
  vec3 normal[3];
  vec4 uv[3];
  vec4 color[3];
};
TraceCorners traceCornersOf(TraceInstance record, uint triangle) {
  uvec4 idx = traceTriangleAt(triangle);
  TraceCorners c;
  for (int k = 0; k < 3; ++k) {
    TraceVertex v = traceVertexAt(idx[k]);
    c.p[k] = (record.world * vec4(v.position.xyz, 1.0)).xyz;
    c.normal[k] = v.normal.xyz;
    c.uv[k] = v.uv;
    c.color[k] = v.color;
  }
  return c;
}

// The mean over the edges of (n_j - n_i) . (p_j - p_i) / |p_j - p_i|^2: 1 / r on a sphere
// (reference_tracer.cpp curvature()), from world positions and transformed normals.
float traceCurvature(TraceInstance record, TraceCorners c) {
  mat3 nm = mat3(record.normalMatrix);
  vec3 n[3] = vec3[](nm * c.normal[0], nm * c.normal[1], nm * c.normal[2]);
  float sum = 0.0;
  int edges = 0;
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3;
    vec3 dp = c.p[j] - c.p[i];
    float len2 = dot(dp, dp);
    float ni = length(n[i]), nj = length(n[j]);
    if (!(len2 > 0.0) || !(ni > 0.0) || !(nj > 0.0)) continue;
    sum += dot(n[j] / nj - n[i] / ni, dp) / len2;
    ++edges;
  }
  return edges > 0 ? sum / float(edges) : 0.0;
}

// A texture of the hit's material at its interpolated uv, with the cone's level of detail.
vec4 traceMaterialTexture(TraceTexture tex, TraceCorners c, vec3 bary, vec3 faceUnit, vec3 d,
                          float coneWidth) {
  if (tex.level < 0) return vec4(1.0);
  vec2 uvs[3];
  for (int k = 0; k < 3; ++k) {
    vec2 raw = tex.texCoord == 1 ? c.uv[k].zw : c.uv[k].xy;
    uvs[k] = vec2(dot(tex.row0.xyz, vec3(raw, 1.0)), dot(tex.row1.xyz, vec3(raw, 1.0)));
  }
  vec2 uv = bary.x * uvs[0] + bary.y * uvs[1] + bary.z * uvs[2];
  float lambda = -1.0;
#if TRACE_CONES
  if ((tex.magFilter != tex.minFilter || tex.mipmap != 0) && coneWidth > 0.0) {
    TraceLevel base = traceLevelAt(tex.level);
    vec2 e1 = uvs[1] - uvs[0], e2 = uvs[2] - uvs[0];
    float texelArea = float(base.width) * float(base.height) * abs(e1.x * e2.y - e1.y * e2.x);
    float worldArea = length(cross(c.p[1] - c.p[0], c.p[2] - c.p[0]));
    if (texelArea > 0.0 && worldArea > 0.0) {
      float cosine = max(abs(dot(faceUnit, d)), 1e-6);
      lambda = 0.5 * log2(texelArea / worldArea) + log2(coneWidth / cosine);
    }
  }
#endif
  return traceSample(tex, uv, lambda);
}

// core/SHADING.md for the hit seen along d, with `left` reflections still allowed there.
TraceSurface traceShade(TraceHit hit, vec3 o, vec3 d, float coneWidth, int left) {
  TraceSurface s;
  TraceInstance record = traceInstanceAt(hit.instance);
  TraceCorners c = traceCornersOf(record, hit.triangle);
  vec3 bary = vec3(1.0 - hit.u - hit.v, hit.u, hit.v);
  vec3 face = record.winding * cross(c.p[1] - c.p[0], c.p[2] - c.p[0]);
  float faceLength = length(face);
  vec3 faceUnit = faceLength > 0.0 ? face / faceLength : vec3(0.0, 1.0, 0.0);
  s.position = o + hit.t * d;
  s.factor = vec3(0.0);
  s.roughness = 0.0;
  s.curvature = 0.0;

  TraceMaterial m = traceMaterialAt(record.material);
  vec4 color = bary.x * c.color[0] + bary.y * c.color[1] + bary.z * c.color[2];
  vec3 a = (m.baseColor * traceMaterialTexture(m.baseColorTexture, c, bary, faceUnit, d,
                                               coneWidth) * color).rgb;
  if ((record.flags & TRACE_UNLIT) != 0u) {
    s.radiance = a;
    return s;
  }
  vec3 e = m.emissive.rgb;
  if (m.emissiveTexture.level >= 0)
    e *= traceMaterialTexture(m.emissiveTexture, c, bary, faceUnit, d, coneWidth).rgb;

  bool backFacing = dot(face, d) > 0.0;
  mat3 nm = mat3(record.normalMatrix);
  vec3 n = nm * (bary.x * c.normal[0] + bary.y * c.normal[1] + bary.z * c.normal[2]);
  float len = length(n);
  n = len > 0.0 ? n / len : faceUnit;
  if (backFacing) n = -n;
  float r = record.tint.w;
  s.radiance = e + (1.0 - r) * a * diffuseLighting(s.position, n);
  if (!(r > 0.0) || left <= 0) return s;
  if ((record.flags & TRACE_PLANAR) != 0u) {
    if (dot(d, record.plane.xyz) >= 0.0) return s;  // seen from behind: R = 0
    s.mirror = record.plane.xyz;
  } else {
    s.mirror = n;
#if TRACE_CONES
    s.curvature = traceCurvature(record, c);
#endif
  }
  s.factor = r * record.tint.rgb * a;
  s.offsetNormal = faceUnit;
  s.roughness = record.roughness;
  return s;
}

// ---- The traced path ------------------------------------------------------------------------
// The origin of a ray leaving p along r: offset along the geometric normal on r's side by 2e-5
// of the coordinates' magnitude (reference_tracer.cpp), so 1 mm and 10 km scenes behave alike.
vec3 traceOffset(vec3 p, vec3 faceUnit, vec3 r) {
  float magnitude = max(max(abs(p.x), abs(p.y)), max(abs(p.z), 1e-3 * uTraceSceneRadius));
  return p + (dot(faceUnit, r) >= 0.0 ? 2e-5 : -2e-5) * magnitude * faceUnit;
}

#if TRACE_GLOSSY
// A direction of the Phong lobe of core/SHADING.md "Glossy lobe" around `axis`.
uint traceRng = 0u;  // seeded per fragment in tracedReflection
float traceRandom() {  // PCG hash of the running state
  traceRng = traceRng * 747796405u + 2891336453u;
  uint word = ((traceRng >> ((traceRng >> 28u) + 4u)) ^ traceRng) * 277803737u;
  return float((word >> 22u) ^ word) * (1.0 / 4294967296.0);
}
vec3 traceLobe(vec3 axis, float roughness) {
  float alpha = max(roughness * roughness, 1e-4);
  float exponent = 2.0 / (alpha * alpha) - 2.0;
  float cosTheta = pow(max(traceRandom(), 1e-12), 1.0 / (exponent + 1.0));
  float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta));
  float phi = 2.0 * PI * traceRandom();
  vec3 helper = abs(axis.x) > 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 t = normalize(cross(helper, axis));
  vec3 b = cross(axis, t);
  return normalize(sinTheta * cos(phi) * t + sinTheta * sin(phi) * b + cosTheta * axis);
}
#endif

// The direction leaving a reflector: the mirror direction, or a lobe sample about it (a sample
// under the surface falls back to the mirror direction). A lobe whose width (sigma, radians,
// core/SHADING.md "Glossy lobe") is within the reflected cone's spread blurs less than the
// pixel's own footprint there: its mean is the mirror direction's radiance, so it is not
// sampled (a ball's image of a glossy floor, minified by the ball's curvature). "Within": up to
// TRACE_LOBE_CONES spreads (paper (b) at 512x512: 1 keeps 49.6 dB on the balls, 2 gives 47.6 dB
// at half the time).
const float TRACE_LOBE_CONES = 2.0;
bool traceSamplesLobe(float roughness, float spread) {
#if TRACE_GLOSSY
  float alpha = max(roughness * roughness, 1e-4);
  float exponent = 2.0 / (alpha * alpha) - 2.0;
  float sigma = exponent > 0.0 ? inversesqrt(exponent) : 1.0;
  return roughness > 0.0 && sigma > TRACE_LOBE_CONES * spread;
#else
  return false;
#endif
}
vec3 traceBounce(vec3 d, vec3 mirror, float roughness, float spread) {
  vec3 m = reflect(d, mirror);
#if TRACE_GLOSSY
  if (traceSamplesLobe(roughness, spread)) {
    vec3 r = traceLobe(m, roughness);
    return dot(r, mirror) > 0.0 ? r : m;
  }
#endif
  return m;
}

// A path being followed: the next ray, what it has gathered, its weight (the product of the
// factors), its cone, its level and the reflections it may still make; and where it stopped
// (traceFollow with stopAtLobe), the vertex whose lobe the next bounce samples.
struct TracePath {
  vec3 o, d;
  uint from;  // the instance the ray leaves
  vec3 radiance, weight;
  float coneWidth, coneSpread;
  int level, left;
  TraceSurface vertex;  // where it stopped
};

TracePath traceStart(vec3 o, vec3 d, float coneWidth, float coneSpread) {
  TracePath p;
  p.o = o;
  p.d = d;
  p.from = uint(uTraceInstance);
  p.radiance = vec3(0.0);
  p.weight = vec3(1.0);
  p.coneWidth = coneWidth;
  p.coneSpread = coneSpread;
  p.level = uTraceLevel;
  p.left = uTraceDepth;
  return p;
}

// The bounce at a hit, and the ray that leaves it.
void traceLeave(inout TracePath p, TraceSurface s) {
  vec3 r = traceBounce(p.d, s.mirror, s.roughness, p.coneSpread);
  p.o = traceOffset(s.position, s.offsetNormal, r);
  p.d = r;
  --p.left;
  ++p.level;
}

// Follows p through up to p.left further reflections, the reference's recursion as a loop;
// true once it ends. With stopAtLobe it stops instead (false) at the first hit whose bounce
// samples a glossy lobe, with that hit in p.vertex and its weight and cone taken: everything up
// to there is the same for every path of the fragment.
bool traceFollow(inout TracePath p, bool stopAtLobe) {
  for (;;) {
    TraceHit hit;
    bool found = traceNearest(p.o, p.d, p.from, hit);
    atomicAdd(traceRays[min(p.level, TRACE_COUNTED_LEVELS - 1)], 1u);
    if (!found) {
      p.radiance += p.weight * uTraceBackground;
      return true;
    }
    float width = p.coneWidth + p.coneSpread * hit.t;
    TraceSurface s = traceShade(hit, p.o, p.d, abs(width), p.left);
    p.radiance += p.weight * s.radiance;
    if (s.factor == vec3(0.0)) return true;
    p.weight *= s.factor;
    p.coneWidth = width;
    p.coneSpread += 2.0 * s.curvature * abs(width);
    p.from = hit.instance;
    if (stopAtLobe && traceSamplesLobe(s.roughness, p.coneSpread)) {
      p.vertex = s;
      return false;
    }
    traceLeave(p, s);
  }
}

// The unit geometric normal of the fragment's triangle on n's side: the offset of the rays that
// leave it, as the reference offsets along its hit triangle's normal.
vec3 traceFragmentFace(vec3 x, vec3 n) {
  vec3 face;
  if (uTraceFirstTriangle >= 0) {
    TraceCorners c = traceCornersOf(traceInstanceAt(uint(uTraceInstance)),
                                    uint(uTraceFirstTriangle + gl_PrimitiveID));
    face = cross(c.p[1] - c.p[0], c.p[2] - c.p[0]);
  } else {
    face = cross(dFdx(x), dFdy(x));
  }
  float len = length(face);
  if (!(len > 0.0)) return n;
  face /= len;
  return dot(face, n) >= 0.0 ? face : -face;
}

// R at the curved reflector's fragment x with shading normal n, seen from uEye.
vec3 tracedReflection(vec3 x, vec3 n) {
  vec3 v = normalize(x - uEye);
  vec3 face = traceFragmentFace(x, n);
  float coneWidth = 0.0, coneSpread = 0.0;
#if TRACE_CONES
  if (uTraceCone.w > 0.0) {
    coneSpread = uTraceCone.w * max(dot(v, uTraceCone.xyz), 0.0);
    coneWidth = coneSpread * length(x - uEye);
  } else {
    coneWidth = uTraceConeWidth;
  }
  // The reflector's own triangle turns its neighbours' rays apart (reference_tracer.cpp).
  if (uTraceFirstTriangle >= 0) {
    TraceInstance self = traceInstanceAt(uint(uTraceInstance));
    coneSpread += 2.0 * traceCurvature(self, traceCornersOf(self, uint(uTraceFirstTriangle +
                                                                     gl_PrimitiveID))) *
                  coneWidth;
  }
#endif
#if TRACE_GLOSSY
  // Paths differ only from where they sample a lobe: up to there they are traced once, and a
  // path that meets none is every path. The random numbers are drawn in the same order as if
  // each path were traced whole.
  traceRng = uint(gl_FragCoord.x) * 1973u + uint(gl_FragCoord.y) * 9277u + 26699u;
  int samples = max(uTraceSamples, 1);
  vec3 r = reflect(v, n);
  TracePath p = traceStart(traceOffset(x, face, r), r, coneWidth, coneSpread);
  TracePath prefix = p;
  // Where the reflector's own lobe is sampled, every path starts at the fragment: the prefix is
  // the fragment itself, one level and reflection before the path's first ray.
  int taken = -1;  // samples finished; -1 while the prefix is followed
  if (traceSamplesLobe(uTraceRoughness, coneSpread)) {
    prefix.d = v;
    prefix.vertex.mirror = n;
    prefix.vertex.roughness = uTraceRoughness;
    prefix.vertex.position = x;
    prefix.vertex.offsetNormal = face;
    ++prefix.left;
    --prefix.level;
    taken = 0;
    p = prefix;
    traceLeave(p, p.vertex);
  }
  // One call of traceFollow (its traversal is most of the shader's code): first the prefix,
  // then each sample from the prefix's end.
  vec3 sum = vec3(0.0);
  for (;;) {
    bool ended = traceFollow(p, taken < 0);
    if (taken < 0) {
      if (ended) return p.radiance;
      prefix = p;
      taken = 0;
    } else {
      sum += p.radiance;
      if (++taken == samples) break;
    }
    p = prefix;
    traceLeave(p, p.vertex);
  }
  return sum / float(samples);
#else
  vec3 r = reflect(v, n);
  TracePath p = traceStart(traceOffset(x, face, r), r, coneWidth, coneSpread);
  traceFollow(p, false);
  return p.radiance;
#endif
}
