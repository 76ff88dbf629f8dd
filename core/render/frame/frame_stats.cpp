// Reflection statistics of a frame: prediction, text and JSON (see frame_stats.h).
#include "core/render/frame/frame_stats.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/gl/types.h"

namespace specula {
namespace {

// The formats of core/render/planar/planar_tracer.cpp and
// core/render/planar/traditional_reflections.cpp.
constexpr gl::TextureFormat kMapColorFormat = gl::TextureFormat::RGBA16F;
constexpr gl::TextureFormat kMapDepthFormat = gl::TextureFormat::Depth32F;

std::string bytesText(double bytes) {
  char buffer[64];
  if (bytes >= 1024.0 * 1024.0 * 1024.0) {
    std::snprintf(buffer, sizeof buffer, "%.2f GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  } else if (bytes >= 1024.0 * 1024.0) {
    std::snprintf(buffer, sizeof buffer, "%.2f MiB", bytes / (1024.0 * 1024.0));
  } else {
    std::snprintf(buffer, sizeof buffer, "%.1f KiB", bytes / 1024.0);
  }
  return buffer;
}

void printNode(const FrameStats& stats, const std::vector<std::vector<int>>& children, int index,
               std::ostringstream& out) {
  const NodeStats& n = stats.nodes[static_cast<std::size_t>(index)];
  const std::string indent(static_cast<std::size_t>(2 + 2 * n.level), ' ');
  char line[256];
  if (n.level == 0) {
    std::snprintf(line, sizeof line, "%smain view  %dx%d, %d objects, %.3f ms\n", indent.c_str(),
                  stats.width, stats.height, n.objectsDrawn, n.gpuMs);
  } else {
    std::snprintf(
        line, sizeof line,
        "%sL%d %s (object %d)  pixels [%d,%d)x[%d,%d), %lld texels, %s, %d objects, %.3f ms\n",
        indent.c_str(), n.level, n.name.c_str(), n.reflector, n.bounds.x0, n.bounds.x1, n.bounds.y0,
        n.bounds.y1, n.texels,
        n.curved ? "sphere map" : n.oblique ? "oblique near plane" : "clip plane", n.objectsDrawn,
        n.gpuMs);
  }
  out << line;
  // Culled children, counted by reason (named as far as they are listed), then the rendered
  // ones in drawing order.
  std::map<int, std::vector<int>> culled;
  for (int c : children[static_cast<std::size_t>(index)]) {
    const NodeStats& child = stats.nodes[static_cast<std::size_t>(c)];
    if (child.status == NodeStatus::Culled) culled[static_cast<int>(child.reason)].push_back(c);
  }
  for (int reason = 0; reason < kCullReasonCount; ++reason) {
    const std::vector<int>& list = culled[reason];
    // The tree's counts; statistics made by hand may have left them out: at least the list.
    const std::size_t count =
        std::max(list.size(), static_cast<std::size_t>(n.culled[static_cast<std::size_t>(reason)]));
    if (count == 0) continue;
    out << indent << "  culled, " << toString(static_cast<CullReason>(reason)) << ": " << count;
    out << " (";
    for (std::size_t k = 0; k < list.size() && k < 6; ++k) {
      out << (k ? ", " : "") << stats.nodes[static_cast<std::size_t>(list[k])].name;
    }
    out << (count > std::min<std::size_t>(list.size(), 6) ? ", ...)" : ")") << "\n";
  }
  for (int c : children[static_cast<std::size_t>(index)]) {
    if (stats.nodes[static_cast<std::size_t>(c)].status == NodeStatus::Rendered) {
      printNode(stats, children, c, out);
    }
  }
}

// "gpu" or "fenced": what the times of the text are.
const char* timeWord(const FrameStats& stats) {
  return stats.passTiming == PassTiming::Fenced ? "fenced" : "gpu";
}

// Up to `most` items of `list`, comma separated, "..." for the rest.
std::string firstOf(const std::vector<std::string>& list, std::size_t most) {
  std::string text;
  for (std::size_t k = 0; k < list.size() && k < most; ++k) text += (k ? ", " : "") + list[k];
  if (list.size() > most) text += ", ...";
  return text;
}

std::string msText(double ms) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", ms);
  return buffer;
}

// The passes: how they were timed, the main view against its reflections, each environment
// map's faces and mips, the gloss filters.
void printPasses(const FrameStats& stats, std::ostringstream& out) {
  out << "passes      " << describe(stats.passTiming) << "\n";
  // The frame: environment maps (faces, mips and their setup), then the main view.
  double facesMs = 0.0, mipsMs = 0.0, mainMs = 0.0;
  int faceCount = 0, mipCount = 0;
  for (const PassStats& p : stats.passes) {
    if (p.parent >= 0) continue;
    if (p.kind == PassKind::EnvFace) {
      facesMs += p.ms;
      ++faceCount;
    } else if (p.kind == PassKind::EnvMips) {
      mipsMs += p.ms;
      ++mipCount;
    } else if (p.kind == PassKind::MainView) {
      mainMs += p.ms;
    }
  }
  out << "            frame " << msText(stats.gpuMs) << " ms: ";
  if (stats.curved == CurvedMethod::ViewIndependent) {
    out << "env maps " << msText(stats.cubeGpuMs) << " (" << faceCount << " faces "
        << msText(facesMs);
    if (mipCount > 0) out << ", " << mipCount << " mip chains " << msText(mipsMs);
    out << "), ";
  }
  out << "main view " << msText(mainMs) << "\n";
  static constexpr const char* kCubeFaces[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  static constexpr const char* kHalves[] = {"+Y half", "-Y half"};
  std::vector<int> envObjects;  // curved reflectors in the order their faces were rendered
  std::vector<std::string> gloss;
  for (std::size_t i = 0; i < stats.passes.size(); ++i) {
    const PassStats& p = stats.passes[i];
    if (p.kind == PassKind::MainView) {
      double reflections = 0.0;
      int count = 0;
      for (const PassStats& c : stats.passes) {
        if (c.parent == static_cast<int>(i) && c.kind == PassKind::Reflection) {
          reflections += c.ms;
          ++count;
        }
      }
      out << "            main view " << msText(p.ms) << " ms: own "
          << msText(std::max(p.ms - reflections, 0.0)) << ", " << count
          << " L1 reflections with their subtrees " << msText(reflections) << "\n";
    } else if ((p.kind == PassKind::EnvFace || p.kind == PassKind::EnvMips) &&
               std::find(envObjects.begin(), envObjects.end(), p.object) == envObjects.end()) {
      envObjects.push_back(p.object);
    } else if (p.kind == PassKind::Gloss) {
      std::string label = p.name;
      if (!p.inEnvFace && p.node >= 0 && static_cast<std::size_t>(p.node) < stats.nodes.size())
        label = "L" + std::to_string(stats.nodes[static_cast<std::size_t>(p.node)].level) + " " +
                label;
      else if (p.inEnvFace)
        label += " (in an env face)";
      gloss.push_back(label + " " + msText(p.ms));
    }
  }
  for (int object : envObjects) {
    std::vector<std::string> faces;
    std::string name, mips;
    for (const PassStats& p : stats.passes) {
      if (p.object != object) continue;
      if (p.kind == PassKind::EnvFace) {
        name = p.name;
        const bool half = stats.envMap == EnvMap::Paraboloid && p.face >= 0 && p.face < 2;
        const bool cube = !half && p.face >= 0 && p.face < 6;
        const std::string label = half   ? kHalves[p.face]
                                  : cube ? kCubeFaces[p.face]
                                         : "face " + std::to_string(p.face);
        faces.push_back(label + " " + msText(p.ms));
      } else if (p.kind == PassKind::EnvMips) {
        name = p.name;
        mips += (mips.empty() ? "" : ", ") + msText(p.ms);
      }
    }
    out << "            env map " << name << " (object " << object << "): ";
    if (!faces.empty()) out << firstOf(faces, 12) << " ms";
    if (!mips.empty()) out << (faces.empty() ? "" : "; ") << "mips " << mips << " ms";
    out << "\n";
  }
  if (!gloss.empty()) {
    out << "            gloss filters (" << gloss.size() << "): " << firstOf(gloss, 8) << " ms\n";
  }
}

}  // namespace

std::string statsObjectName(const Scene& scene, int index) {
  const Object& o = scene.objects[static_cast<std::size_t>(index)];
  // The node's name; the mesh's where the node has several (one object per primitive).
  if (o.node >= 0 && static_cast<std::size_t>(o.node) < scene.nodes.size()) {
    const Node& node = scene.nodes[static_cast<std::size_t>(o.node)];
    const std::string& mesh = scene.meshes[static_cast<std::size_t>(o.mesh)].name;
    if (node.meshes.size() > 1 && !mesh.empty()) return mesh;
    if (!node.name.empty()) return node.name;
  }
  return "objects[" + std::to_string(index) + "]";
}

std::size_t mapColorBytesPerTexel() {
  return static_cast<std::size_t>(gl::bytesPerTexel(kMapColorFormat));
}
std::size_t mapDepthBytesPerTexel() {
  return static_cast<std::size_t>(gl::bytesPerTexel(kMapDepthFormat));
}

std::size_t predictTextureBytes(ReflectionMethod method, const ReflectionTree& tree) {
  const std::size_t texels = static_cast<std::size_t>(tree.settings.mapWidth) *
                             static_cast<std::size_t>(tree.settings.mapHeight);
  switch (method) {
    case ReflectionMethod::ReflectionTracing:
      return static_cast<std::size_t>(tree.deepestLevel()) * texels *
             (mapColorBytesPerTexel() + mapDepthBytesPerTexel());
    case ReflectionMethod::Stencil: return 0;
    case ReflectionMethod::Traditional: {
      const auto count = static_cast<std::size_t>(tree.renderedReflections());
      return count == 0
                 ? 0
                 : count * texels * mapColorBytesPerTexel() + texels * mapDepthBytesPerTexel();
    }
  }
  return 0;
}

FrameStats statsFromTree(const Scene& scene, const ReflectionTree& tree, ReflectionMethod method) {
  FrameStats stats;
  const TreeSettings& s = tree.settings;
  stats.method = method;
  stats.width = s.width;
  stats.height = s.height;
  stats.mapWidth = s.mapWidth;
  stats.mapHeight = s.mapHeight;
  stats.maxDepth = s.maxDepth;
  stats.culling = s.culling;
  stats.planarReflectors = static_cast<int>(tree.planarReflectors.size());
  if (s.viewDependent) {
    stats.curved = CurvedMethod::ViewDependent;
    stats.curvedReflectors = static_cast<int>(tree.curvedReflectors.size());
    stats.sphereProjection = s.sphereProjection;
    stats.sphereFov = s.sphereFov;
  }
  stats.nodes.reserve(tree.nodes.size());
  for (const ReflectionNode& node : tree.nodes) {
    NodeStats n;
    n.reflector = node.reflector;
    n.curved = node.curved;
    n.name = node.reflector < 0 ? "main view" : statsObjectName(scene, node.reflector);
    n.level = node.level;
    n.parent = node.parent;
    n.status = node.status;
    n.reason = node.reason;
    n.bounds = node.bounds;
    n.contribution = node.contribution();
    n.scaleStep = node.scaleStep;
    n.culled = node.culled;
    n.unlistedCulled = node.unlistedCulled;
    if (node.view >= 0) {
      const TreeView& view = tree.views[static_cast<std::size_t>(node.view)];
      // The traditional method renders whole textures, whatever the scissor.
      n.texels = method == ReflectionMethod::Traditional && node.level > 0
                     ? static_cast<long long>(s.mapWidth) * s.mapHeight
                     : view.scissor.area();
      n.oblique = view.oblique;
      n.objectsDrawn = view.drawnObjects;
      if (node.level > 0) stats.texelsRendered += n.texels;
    }
    stats.nodes.push_back(std::move(n));
  }
  stats.reflectionsPerLevel = tree.reflectionsPerLevel();
  stats.reflections = tree.renderedReflections();
  stats.predictedTextureBytes = predictTextureBytes(method, tree);
  const double texels = static_cast<double>(s.mapWidth) * static_cast<double>(s.mapHeight);
  const double colour = static_cast<double>(mapColorBytesPerTexel());
  const double depth = static_cast<double>(mapDepthBytesPerTexel());
  stats.traditionalBytes =
      stats.reflections == 0
          ? 0
          : static_cast<std::size_t>(stats.reflections * texels * colour + texels * depth);
  stats.traditionalWorstCaseTextures =
      fullTreeReflections(static_cast<long long>(tree.planarReflectors.size()), s.maxDepth);
  stats.traditionalWorstCaseBytes =
      stats.traditionalWorstCaseTextures == 0
          ? 0.0
          : static_cast<double>(stats.traditionalWorstCaseTextures) * texels * colour +
                texels * depth;
  return stats;
}

std::string sphereProjectionText(const FrameStats& stats) {
  if (stats.sphereProjection == SphereProjection::Ball) return "ball";
  char text[64];
  std::snprintf(text, sizeof text, "perspective, %.0f degrees", static_cast<double>(stats.sphereFov));
  return text;
}

std::string formatStatsText(const FrameStats& stats) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line,
                "reflections %s, depth %d, culling %s, %d planar reflectors, maps %dx%d\n",
                toString(stats.method), stats.maxDepth, stats.culling ? "on" : "off",
                stats.planarReflectors, stats.mapWidth, stats.mapHeight);
  out << line << "tree\n";
  std::vector<std::vector<int>> children(stats.nodes.size());
  for (std::size_t i = 1; i < stats.nodes.size(); ++i) {
    const int p = stats.nodes[i].parent;
    if (p >= 0) children[static_cast<std::size_t>(p)].push_back(static_cast<int>(i));
  }
  if (!stats.nodes.empty()) printNode(stats, children, 0, out);
  out << "per level  ";
  if (stats.reflectionsPerLevel.empty()) out << " none (depth 0)";
  for (std::size_t l = 0; l < stats.reflectionsPerLevel.size(); ++l) {
    out << " L" << (l + 1) << " " << stats.reflectionsPerLevel[l];
  }
  std::snprintf(line, sizeof line, ", %d reflections in all\n", stats.reflections);
  out << line;
  const double screen = static_cast<double>(stats.width) * static_cast<double>(stats.height);
  std::snprintf(line, sizeof line, "texels      %lld (%.2f x the screen)\n", stats.texelsRendered,
                screen > 0 ? static_cast<double>(stats.texelsRendered) / screen : 0.0);
  out << line;
  out << "memory      " << toString(stats.method) << ": " << stats.textureBytes << " bytes ("
      << bytesText(static_cast<double>(stats.textureBytes)) << "), predicted "
      << stats.predictedTextureBytes << "\n";
  out << "            " << stats.mapLevels << " map levels held, " << stats.plannedLevels
      << " planned\n";
  out << "            tree: " << stats.nodes.size() << " nodes, " << stats.treeBytes << " bytes ("
      << bytesText(static_cast<double>(stats.treeBytes)) << ") of CPU memory\n";
  out << "            traditional: " << stats.reflections << " textures, " << stats.traditionalBytes
      << " bytes (" << bytesText(static_cast<double>(stats.traditionalBytes)) << "); worst case "
      << stats.traditionalWorstCaseTextures << " textures, "
      << bytesText(stats.traditionalWorstCaseBytes) << "\n";
  if (stats.curved == CurvedMethod::ViewDependent) {
    int maps = 0;
    for (const NodeStats& n : stats.nodes) maps += n.curved && n.status == NodeStatus::Rendered;
    std::snprintf(line, sizeof line,
                  "curved      view-dependent: %d reflectors, %d sphere maps (%s) in the "
                  "levels' maps\n",
                  stats.curvedReflectors, maps, sphereProjectionText(stats).c_str());
    out << line;
  } else if (stats.curved == CurvedMethod::Traced) {
    out << "curved      traced: " << stats.curvedReflectors << " reflectors, " << stats.tracedRays
        << " rays (" << tracedRaysText(stats);
    std::snprintf(line, sizeof line, "), %.3f ms %s\n", stats.traceMs, timeWord(stats));
    out << line << "            BVH " << stats.traceTopNodes << " top nodes over "
        << stats.traceInstances << " instances, " << stats.traceMeshNodes << " mesh nodes over "
        << stats.traceTriangles << " triangles; buffers " << stats.traceBytes << " bytes ("
        << bytesText(static_cast<double>(stats.traceBytes)) << ")\n";
  } else if (stats.curved != CurvedMethod::None) {
    std::snprintf(line, sizeof line,
                  "curved      %s, %s maps (%s): %d reflectors, %d faces of %dx%d per map, %d "
                  "rendered this frame, %d maps completed (generation %d), %.3f ms %s\n",
                  toString(stats.curved), toString(stats.envMap), toString(stats.envUpdate),
                  stats.curvedReflectors, stats.envFacesPerMap, stats.envSize, stats.envSize,
                  stats.cubeFacesRendered, stats.envMapsCompleted, stats.cubeGenerations,
                  stats.cubeGpuMs, timeWord(stats));
    out << line << "            " << toString(stats.envMap) << " memory " << stats.cubeBytes
        << " bytes (" << bytesText(static_cast<double>(stats.cubeBytes)) << "), lookup "
        << toString(stats.envCorrection) << ": " << stats.distanceReflectors << " distance, "
        << stats.proxyBoxReflectors << " box, " << stats.directionReflectors << " off\n";
  }
  if (!stats.curvedChoice.empty() && stats.curved != CurvedMethod::None && stats.curvedReflectors > 0)
    out << "            curved " << toString(stats.curved) << " chosen by auto: "
        << stats.curvedChoice << "\n";
  if (stats.gloss) {
    std::snprintf(line, sizeof line,
                  "gloss       %s filter: %d maps, %lld texels filtered, %zu bytes\n",
                  toString(stats.glossFilter), stats.glossMaps, stats.glossTexels,
                  stats.glossBytes);
    out << line;
  }
  const long long saved = stats.trianglesFull - stats.trianglesDrawn;
  std::snprintf(line, sizeof line,
                "triangles   %lld drawn, %lld objects; lod %s: %lld triangles saved (%.1f%%), "
                "%lld objects simplified\n",
                stats.trianglesDrawn, stats.objectsDrawn,
                stats.lod ? "on" : "off", saved,
                stats.trianglesFull > 0 ? 100.0 * static_cast<double>(saved) /
                                              static_cast<double>(stats.trianglesFull)
                                        : 0.0,
                stats.lodReducedObjects);
  out << line;
  printPasses(stats, out);
  std::snprintf(line, sizeof line, "time        %s %.3f ms, tree %.3f ms, cpu %.3f ms\n",
                timeWord(stats), stats.gpuMs, stats.treeMs, stats.cpuMs);
  out << line;
  std::snprintf(line, sizeof line, "shaders     %d programs compiled this frame, %.1f ms cpu\n",
                stats.programsCompiled, stats.compileMs);
  out << line;
  return out.str();
}

std::string formatStatsJson(const FrameStats& stats) {
  nlohmann::json j;
  j["method"] = toString(stats.method);
  j["width"] = stats.width;
  j["height"] = stats.height;
  j["mapWidth"] = stats.mapWidth;
  j["mapHeight"] = stats.mapHeight;
  j["maxDepth"] = stats.maxDepth;
  j["culling"] = stats.culling;
  j["planarReflectors"] = stats.planarReflectors;
  j["reflections"] = stats.reflections;
  j["reflectionsPerLevel"] = stats.reflectionsPerLevel;
  j["texelsRendered"] = stats.texelsRendered;
  j["textureBytes"] = stats.textureBytes;
  j["predictedTextureBytes"] = stats.predictedTextureBytes;
  j["traditionalBytes"] = stats.traditionalBytes;
  j["traditionalWorstCaseTextures"] = stats.traditionalWorstCaseTextures;
  j["traditionalWorstCaseBytes"] = stats.traditionalWorstCaseBytes;
  j["curved"] = toString(stats.curved);
  j["curvedChoice"] = stats.curvedChoice;
  j["curvedReflectors"] = stats.curvedReflectors;
  j["sphereProjection"] = toString(stats.sphereProjection);
  j["sphereFov"] = stats.sphereFov;
  j["envSize"] = stats.envSize;
  j["envMap"] = toString(stats.envMap);
  j["envUpdate"] = toString(stats.envUpdate);
  j["envFacesPerMap"] = stats.envFacesPerMap;
  j["envMapsCompleted"] = stats.envMapsCompleted;
  j["cubeFacesRendered"] = stats.cubeFacesRendered;
  j["cubeGenerations"] = stats.cubeGenerations;
  j["cubeBytes"] = stats.cubeBytes;
  j["cubeGpuMs"] = stats.cubeGpuMs;
  j["envMipsGenerated"] = stats.envMipsGenerated;
  j["tracedRays"] = stats.tracedRays;
  j["tracedRaysPerLevel"] = stats.tracedRaysPerLevel;
  j["traceInstances"] = stats.traceInstances;
  j["traceTriangles"] = stats.traceTriangles;
  j["traceTopNodes"] = stats.traceTopNodes;
  j["traceMeshNodes"] = stats.traceMeshNodes;
  j["traceBytes"] = stats.traceBytes;
  j["traceMs"] = stats.traceMs;
  j["gloss"] = stats.gloss;
  j["glossFilter"] = toString(stats.glossFilter);
  j["glossMaps"] = stats.glossMaps;
  j["glossTexels"] = stats.glossTexels;
  j["glossBytes"] = stats.glossBytes;
  j["envCorrection"] = toString(stats.envCorrection);
  j["proxyBoxReflectors"] = stats.proxyBoxReflectors;
  j["distanceReflectors"] = stats.distanceReflectors;
  j["directionReflectors"] = stats.directionReflectors;
  j["plannedLevels"] = stats.plannedLevels;
  j["mapLevels"] = stats.mapLevels;
  j["lod"] = stats.lod;
  j["lodPixels"] = stats.lodPixels;
  j["trianglesDrawn"] = stats.trianglesDrawn;
  j["trianglesFull"] = stats.trianglesFull;
  j["trianglesSavedByLod"] = stats.trianglesFull - stats.trianglesDrawn;
  j["objectsDrawn"] = stats.objectsDrawn;
  j["lodReducedObjects"] = stats.lodReducedObjects;
  j["passTiming"] = toString(stats.passTiming);
  j["programsCompiled"] = stats.programsCompiled;
  j["compileMs"] = stats.compileMs;
  j["gpuMs"] = stats.gpuMs;
  j["treeMs"] = stats.treeMs;
  j["treeBytes"] = stats.treeBytes;
  j["cpuMs"] = stats.cpuMs;
  nlohmann::json nodes = nlohmann::json::array();
  for (const NodeStats& n : stats.nodes) {
    nlohmann::json node;
    node["reflector"] = n.reflector;
    node["curved"] = n.curved;
    node["name"] = n.name;
    node["level"] = n.level;
    node["parent"] = n.parent;
    node["status"] = n.status == NodeStatus::Rendered ? "rendered" : "culled";
    node["reason"] = n.status == NodeStatus::Rendered ? "" : toString(n.reason);
    node["contribution"] = n.contribution;
    node["scaleStep"] = n.scaleStep;
    node["bounds"] = {n.bounds.x0, n.bounds.y0, n.bounds.x1, n.bounds.y1};
    node["texels"] = n.texels;
    node["oblique"] = n.oblique;
    node["objectsDrawn"] = n.objectsDrawn;
    node["gpuMs"] = n.gpuMs;
    node["unlistedCulled"] = n.unlistedCulled;
    nodes.push_back(std::move(node));
  }
  j["nodes"] = std::move(nodes);
  nlohmann::json passes = nlohmann::json::array();
  for (const PassStats& p : stats.passes) {
    nlohmann::json pass;
    pass["kind"] = toString(p.kind);
    pass["parent"] = p.parent;
    pass["node"] = p.node;
    pass["inEnvFace"] = p.inEnvFace;
    pass["object"] = p.object;
    pass["face"] = p.face;
    pass["name"] = p.name;
    pass["ms"] = p.ms;
    passes.push_back(std::move(pass));
  }
  j["passes"] = std::move(passes);
  return j.dump(2) + "\n";
}

std::size_t reflectionBytes(const FrameStats& stats) {
  return stats.textureBytes + stats.cubeBytes + stats.glossBytes + stats.traceBytes;
}

std::string tracedRaysText(const FrameStats& stats) {
  std::string text;
  for (std::size_t l = 0; l < stats.tracedRaysPerLevel.size(); ++l)
    text += (l > 0 ? ", L" : "L") + std::to_string(l + 1) + " " +
            std::to_string(stats.tracedRaysPerLevel[l]);
  return text.empty() ? "none" : text;
}

std::vector<std::string> tracedSummaryLines(const FrameStats& stats) {
  if (stats.curved != CurvedMethod::Traced) return {};
  // Short lines: the maps panel is about 250 pixels wide.
  char line[160];
  std::vector<std::string> lines = {"traced: no environment maps"};
  std::snprintf(line, sizeof line, "%d reflectors, %llu rays", stats.curvedReflectors,
                static_cast<unsigned long long>(stats.tracedRays));
  lines.emplace_back(line);
  // The rays by level, two levels a line.
  const std::vector<std::uint64_t>& perLevel = stats.tracedRaysPerLevel;
  for (std::size_t l = 0; l < perLevel.size(); l += 2) {
    std::string text = (l == 0 ? "rays: L" : "      L") + std::to_string(l + 1) + " " +
                       std::to_string(perLevel[l]);
    if (l + 1 < perLevel.size())
      text += ", L" + std::to_string(l + 2) + " " + std::to_string(perLevel[l + 1]);
    lines.push_back(text);
  }
  std::snprintf(line, sizeof line, "BVH %d top nodes, %d objects", stats.traceTopNodes,
                stats.traceInstances);
  lines.emplace_back(line);
  std::snprintf(line, sizeof line, "%d nodes over %d triangles", stats.traceMeshNodes,
                stats.traceTriangles);
  lines.emplace_back(line);
  lines.push_back("buffers " + bytesText(static_cast<double>(stats.traceBytes)));
  std::snprintf(line, sizeof line, "trace %.3f ms %s", stats.traceMs, timeWord(stats));
  lines.emplace_back(line);
  return lines;
}

}  // namespace specula
