// The viewer's overlay panels (see view_viewer.h): settings (generated from the settings table
// of core/render/frame/settings_io.h), help, reflection maps per level, the reflection tree as in
// the paper's Fig. 3, graphs, the reference and messages.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/view_viewer.h"
#include "core/bench/effective_settings.h"
#include "core/render/curved/traced_reflections.h"
#include "core/render/frame/render_plan.h"
#include "core/gl/pipeline.h"

namespace specula::app {
namespace {

constexpr float kPanelGap = 10.0f;

// Level colours of the tree diagram (level 0 = the eye).
constexpr ui::Color kLevelColors[] = {
    ui::rgba(235, 235, 235), ui::rgba(110, 170, 255), ui::rgba(120, 220, 140),
    ui::rgba(250, 200, 90),  ui::rgba(240, 120, 120), ui::rgba(200, 140, 250),
};
constexpr ui::Color kCulled = ui::rgba(120, 124, 132);

ui::Color levelColor(int level) {
  return kLevelColors[static_cast<std::size_t>(std::clamp(level, 0, 5))];
}

std::string bytesText(double bytes) {
  char text[32];
  if (bytes >= 1024.0 * 1024.0) {
    std::snprintf(text, sizeof text, "%.1f MiB", bytes / (1024.0 * 1024.0));
  } else {
    std::snprintf(text, sizeof text, "%.1f KiB", bytes / 1024.0);
  }
  return text;
}

std::vector<float> toVector(const std::deque<float>& d) { return std::vector<float>(d.begin(), d.end()); }

// A circle as a fan of triangles.
void addCircle(ui::DrawList& list, glm::vec2 c, float r, ui::Color color, bool filled) {
  constexpr int kSegments = 16;
  glm::vec2 prev = c + glm::vec2(r, 0.0f);
  for (int i = 1; i <= kSegments; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / kSegments;
    const glm::vec2 p = c + r * glm::vec2(std::cos(a), std::sin(a));
    if (filled) {
      list.addTriangleFilled(c, prev, p, color);
    } else {
      list.addLine(prev, p, color, 1.5f);
    }
    prev = p;
  }
}

// A table field's slider: its drag span ends at sliderMax where the accepted range is too wide
// to drag, typing reaches max; a special value (depth's "scene") is the span's first value.
ui::SliderLimits sliderLimits(const SettingField& field) {
  ui::SliderLimits limits;
  limits.min = limits.typedMin = field.min;
  limits.typedMax = field.max;
  limits.max = field.sliderMax > 0.0 ? std::min(field.sliderMax, field.max) : field.max;
  limits.step = field.sliderStep;
  if (field.specialName != nullptr) {
    limits.min = std::min(limits.min, static_cast<double>(field.specialValue));
    limits.typedMin = limits.min;
  }
  return limits;
}

}  // namespace

void Viewer::solidBox(glm::vec2 size, ui::Color color) {
  const glm::vec2 uv = mUi->fontAtlas().whiteUv;
  mUi->image({mUi->fontAtlas().textureId, 0}, size, uv, uv, color);
}

void Viewer::drawPanels() {
  const glm::vec2 display(mWindow->windowSize());
  const glm::ivec2 fb = mWindow->framebufferSize();
  mOverlay.framebufferScale = display.x > 0.0f ? static_cast<float>(fb.x) / display.x : 1.0f;
  mHoveredNode = -1;
  layoutPanels();
  if (mShowPanels) {
    settingsPanel();
    mapsPanel();
    treePanel();
    graphsPanel();
  }
  benchPanel();
  referencePanel();  // small, and what side by side is about: stays when the others are hidden
  if (mShowHelp) helpPanel();
  messagesPanel();
}

void Viewer::layoutPanels() {
  // Last frame's messages may expire this frame: the panel is laid out as it will be drawn.
  const bool shown[kPanelTitles.size()] = {
      mShowPanels, mShowPanels, mReference.running() || mReferenceResult.has_value(),
      mBenchPending || mBench.started(), mShowHelp, !mMessages.empty(), mShowPanels, mShowPanels};
  constexpr LayoutColumn kColumns[kPanelTitles.size()] = {
      LayoutColumn::Left,   LayoutColumn::Left,   LayoutColumn::Middle, LayoutColumn::Middle,
      LayoutColumn::Middle, LayoutColumn::Middle, LayoutColumn::Right,  LayoutColumn::Right};
  std::vector<LayoutPanel> panels;
  for (std::size_t i = 0; i < kPanelTitles.size(); ++i) {
    LayoutPanel p;
    p.column = kColumns[i];
    p.shown = shown[i];
    if (auto need = mUi->panelNeed(kPanelTitles[i])) {
      p.natural = need->natural;
      p.collapsed = need->collapsed;
    }
    panels.push_back(p);
  }
  LayoutSpace space;
  space.display = glm::vec2(mWindow->windowSize());
  space.gap = kPanelGap;
  space.titleHeight = mUi->font().lineHeight() + 2.0f * mUi->style().framePadding.y;
  const std::vector<LayoutPlace> places = app::layoutPanels(space, panels);
  mPlaces.clear();
  for (std::size_t i = 0; i < kPanelTitles.size(); ++i) mPlaces[kPanelTitles[i]] = places[i];
  // The room between the side columns, which the bench sizes its chart to.
  float left = 0.0f, right = space.display.x;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (!panels[i].shown || places[i].rect.width() <= 0.0f) continue;
    if (panels[i].column == LayoutColumn::Left) left = std::max(left, places[i].rect.max.x);
    if (panels[i].column == LayoutColumn::Right) right = std::min(right, places[i].rect.min.x);
  }
  mMiddleRoom = std::max(0.0f, right - left - 2.0f * kPanelGap);
}

ui::PanelDesc Viewer::placedDesc(const std::string& title) const {
  ui::PanelDesc desc;
  desc.placed = true;
  if (auto it = mPanelsCollapsed.find(title); it != mPanelsCollapsed.end())
    desc.startCollapsed = it->second;
  const auto place = mPlaces.find(title);
  if (place == mPlaces.end()) return desc;
  const ui::Rect& r = place->second.rect;
  desc.position = r.min;
  // Sized to its content until it has been measured; a fixed width in the side columns (so
  // that a column is one width), a fixed height where it scrolls.
  desc.size = {r.width() > 0.0f ? r.width() : 0.0f, place->second.scrolls ? r.height() : 0.0f};
  return desc;
}

void Viewer::settingsPanel() {
  const ui::PanelDesc desc = placedDesc("Settings");
  if (mUi->beginPanel("Settings", desc)) {
    frameSummary();
    mUi->separator();
    settingWidgets();
    mUi->separator();
    cameraAndTimeWidgets();
    mUi->separator();
    if (mUi->button("Screenshot (P)")) mScreenshotRequests.push_back({"", 0});
    mUi->sameLine();
    mUi->checkbox("EXR too", &mExr);
    mUi->sameLine();
    if (mUi->button("Reference (R)")) mReferenceRequested = true;
    mUi->textColored(mUi->style().textDisabled, "F1: keys");
  }
  mUi->endPanel();
}

void Viewer::frameSummary() {
  const std::string name = std::filesystem::path(mScene->sourcePath).filename().string();
  mUi->textf("%s: %zu objects, %zu triangles", name.c_str(), mScene->objects.size(), mScene->triangleCount());
  if (mFrameOk) {
    mUi->textf("%dx%d  %.1f ms cpu, %.1f ms gpu", mStats.width, mStats.height, mStats.cpuMs, mStats.gpuMs);
    mUi->textf("%d reflections, depth %d, %d planar reflectors", mStats.reflections, mStats.maxDepth,
               mStats.planarReflectors);
  } else if (!mRenderError.empty()) {
    mUi->textColored(ui::rgba(255, 120, 110), mRenderError);
  }
  // What the renderer decided this scene needs (core/render/frame/render_plan.h) beside what it
  // holds after the frame.
  if (mFrameOk && mRenderer->lastPlan() && mUi->collapsingHeader("Render plan")) {
    std::istringstream lines(formatPlanText(*mRenderer->lastPlan()));
    for (std::string line; std::getline(lines, line);) mUi->text(line);
    if (mCurvedBudget.overBudget())
      mUi->text("curved auto: view-independent, " + mCurvedBudget.reason());
    // The traced method holds storage buffers where the others hold environment maps.
    const bool traced = mStats.curved == CurvedMethod::Traced;
    const std::size_t curvedBytes = traced ? mStats.traceBytes : mStats.cubeBytes;
    mUi->textColored(mUi->style().textDisabled,
                     "held: " + std::to_string(mStats.mapLevels) + " map levels, " +
                         bytesText(static_cast<double>(mStats.textureBytes)) + " maps, " +
                         bytesText(static_cast<double>(curvedBytes)) +
                         (traced ? " trace buffers" : " environment maps"));
  }
}

// Every render setting from the one table, so a new RenderSettings field shows up here. Beside
// each, what is in effect where it differs (curved "auto" drawn as traced; the stencil method
// draws no curved reflections), or that it has no effect on this scene with these settings.
void Viewer::settingWidgets() {
  // What this frame is drawn with: the viewer's frame budget swaps in maps for auto. The notes
  // depend on nothing else (and the scene), so they are worked out when that changes.
  const RenderSettings drawn = mCurvedBudget.apply(mSettings);
  if (!mSettingNotes.valid || mSettingNotes.set != mSettings || mSettingNotes.drawn != drawn) {
    mSettingNotes.notes = settingNotes(drawn);
    mSettingNotes.set = mSettings;
    mSettingNotes.drawn = drawn;
    mSettingNotes.valid = true;
  }
  const std::vector<std::string> notes = mSettingNotes.notes;  // the widgets may change them
  std::size_t i = 0;
  for (const SettingField& field : settingFields()) {
    const std::string& note = notes[i++];
    if (isSizeField(field)) continue;
    settingWidget(field);
    mUi->tooltip(field.help);
    if (note.empty()) continue;
    mUi->sameLine();
    mUi->textColored(mUi->style().textDisabled, note);
  }
}

std::vector<std::string> Viewer::settingNotes(const RenderSettings& drawn) const {
  const bool canTrace = tracingSupported();
  const RenderSettings effective = bench::effectiveSettings(*mScene, drawn, canTrace);
  std::vector<std::string> notes;
  for (const SettingField& field : settingFields()) {
    // The budget is the viewer's own: it matters while auto would trace.
    const bool budget = field.floatMember == &RenderSettings::frameBudget;
    const bool inEffect =
        budget ? mSettings.curved == CurvedMethod::Auto &&
                     chooseCurved(*mScene, mSettings, canTrace).method == CurvedMethod::Traced
               : bench::settingHasEffect(*mScene, drawn, field, canTrace);
    // A value the settings force (the stencil method's curved "none", auto's choice) is shown;
    // one merely reset to its default by effectiveSettings is not in effect at all.
    const std::string set = settingText(field, mSettings), used = settingText(field, effective);
    const bool forced = used != set && used != settingText(field, RenderSettings{});
    std::string note;
    if (!budget && field.specialName == nullptr && used != set && (inEffect || forced))
      note = "= " + used;
    else if (!inEffect)
      note = "(no effect)";
    notes.push_back(std::move(note));
  }
  return notes;
}

void Viewer::settingWidget(const SettingField& field) {
  switch (field.kind) {
    case SettingKind::Int: {
      int& value = mSettings.*field.intMember;
      // A value with a name (depth's "scene") sits at the slider's start, shown by its name:
      // "scene (2)" with the depth it stands for.
      std::string named;
      if (field.specialName != nullptr && value == field.specialValue) {
        named = field.specialName;
        if (field.intMember == &RenderSettings::maxDepth)
          named += " (" + std::to_string(mSettings.effectiveDepth(mScene->defaultDepth)) + ")";
      }
      mUi->sliderInt(field.label, &value, sliderLimits(field), named);
      break;
    }
    case SettingKind::Float:
      mUi->sliderFloat(field.label, &(mSettings.*field.floatMember), sliderLimits(field));
      break;
    case SettingKind::Bool: mUi->checkbox(field.label, &(mSettings.*field.boolMember)); break;
    case SettingKind::Enum: {
      int index = field.getIndex(mSettings);
      if (mUi->combo(field.label, &index, std::span<const std::string_view>(field.choices)))
        field.setIndex(mSettings, index);
      break;
    }
  }
}

void Viewer::cameraAndTimeWidgets() {
  int mode = mRig.mode() == CameraMode::Orbit ? 0 : 1;
  if (mUi->combo("Camera mode", &mode, {"orbit", "fly"}))
    mRig.setMode(mode == 0 ? CameraMode::Orbit : CameraMode::Fly);
  if (!mScene->cameras.empty()) {
    std::vector<std::string> names{"free"};
    for (std::size_t i = 0; i < mScene->cameras.size(); ++i)
      names.push_back(std::to_string(i) + ": " + (mScene->cameras[i].name.empty() ? "camera" : mScene->cameras[i].name));
    int current = mFollowCamera ? mCameraIndex + 1 : 0;
    if (mUi->combo("glTF camera", &current, std::span<const std::string>(names)) && current > 0)
      selectCamera(current - 1);
  }
  if (mDuration > 0.0f) {
    if (mUi->button(mPlaying ? "Pause" : "Play")) mPlaying = !mPlaying;
    mUi->sameLine();
    mUi->sliderFloat("Time", &mTime, 0.0f, mDuration, "%.2f s");
  }
}

void Viewer::helpPanel() {
  if (mUi->beginPanel("Keys (F1)", placedDesc("Keys (F1)"))) {
    for (const auto& [keys, what] : viewerKeyHelp()) {
      mUi->textColored(ui::rgba(250, 200, 90), keys);
      mUi->sameLine(std::max(8.0f, 130.0f - mUi->font().measure(keys).x));
      mUi->text(what);
    }
    mUi->separator();
    mUi->text("Drop a .gltf or .glb file on the window to open it.");
  }
  mUi->endPanel();
}

void Viewer::mapsPanel() {
  const ui::PanelDesc desc = placedDesc("Reflection maps");
  if (mUi->beginPanel("Reflection maps", desc)) {
    if (!mFrameOk) {
      mUi->text("no frame");
    } else if (mSettings.method == ReflectionMethod::Stencil) {
      mUi->text("stencil method: no textures,\nreflections draw into the screen");
      selectedMapImage();
    } else {
      selectedMapImage();  // first: the panel may scroll
      planarMapImages();
    }
    if (mFrameOk && mStats.curved == CurvedMethod::ViewIndependent) envMapImages();
    if (mFrameOk && mStats.curved == CurvedMethod::Traced) tracedSummary();
  }
  mUi->endPanel();
}

std::string Viewer::nodeLabel(int node) const {
  if (node < 0 || node >= static_cast<int>(mStats.nodes.size())) return "no node";
  const NodeStats& n = mStats.nodes[static_cast<std::size_t>(node)];
  return "node " + std::to_string(node) + " " + n.name;
}

// Each map with what it holds and when it was drawn. A level's map is reused by every
// reflection of the level, so it holds the last one; the selected node's is kept apart.
void Viewer::planarMapImages() {
  const auto& maps = mTaps.maps();
  if (maps.empty()) {
    mUi->text(mStats.reflections == 0 ? "no reflections this frame" : "maps not found");
  }
  if (mMapTex.size() < maps.size()) mMapTex.resize(maps.size());
  const bool traditional = mSettings.method == ReflectionMethod::Traditional;
  const std::size_t shown = std::min<std::size_t>(maps.size(), traditional ? 8 : 12);
  for (std::size_t i = 0; i < shown; ++i) {
    const TappedTexture& m = maps[i];
    const float width = 160.0f;
    const float height = m.width > 0 ? width * static_cast<float>(m.height) / static_cast<float>(m.width) : width;
    if (traditional) {
      mUi->textf("texture %zu (%dx%d)", i, m.width, m.height);
      mUi->textColored(mUi->style().textDisabled, "holds " + nodeLabel(m.node));
    } else {
      mUi->textf("level %d map (%dx%d): %d refl.", m.level + 1, m.width, m.height,
                 i < mStats.reflectionsPerLevel.size() ? mStats.reflectionsPerLevel[i] : 0);
      // What the image holds: the level's last reflection that shows on the screen.
      std::string holds = m.node < 0 ? "none of them shows on the screen" : "holds " + nodeLabel(m.node);
      if (m.sphereMap) holds += ", sphere map";
      mUi->textColored(mUi->style().textDisabled, holds);
      if (m.lastNode != m.node)
        mUi->textColored(mUi->style().textDisabled, "drawn over by off-screen node " + std::to_string(m.lastNode));
    }
    mUi->textColored(mUi->style().textDisabled, "frame " + std::to_string(m.frame) + " (this frame)");
    // Only reflections no pixel shows (culling off, mirrors behind the eye): background.
    if (!traditional && m.node < 0) continue;
    mUi->image({bindTexture(mMapTex[i], m.name), 0}, {width, height}, {0, 1}, {1, 0});
  }
  if (shown < maps.size()) mUi->textf("... and %zu more", maps.size() - shown);
  mUi->textf("texture memory %s", bytesText(static_cast<double>(mStats.textureBytes)).c_str());
}

void Viewer::selectedMapImage() {
  if (mSelectedPath.empty()) return;
  const TappedTexture& m = mTaps.selected();
  if (mSelectedNode < 0) {
    mUi->text("selected reflection: not rendered");
    mUi->separator();
    return;
  }
  mUi->text("selected: " + nodeLabel(mSelectedNode));
  if (m.name == 0) {
    const bool curved = mStats.nodes[static_cast<std::size_t>(mSelectedNode)].curved;
    mUi->text(curved ? "its environment map: below" : "no map: this method draws none");
    mUi->separator();
    return;
  }
  const bool traditional = mSettings.method == ReflectionMethod::Traditional;
  mUi->textColored(mUi->style().textDisabled,
                   traditional ? "its texture" : "level " + std::to_string(m.level + 1) + " map as it sampled it");
  mUi->textColored(mUi->style().textDisabled, "frame " + std::to_string(m.frame) + " (this frame)");
  const float width = 160.0f;
  const float height = m.width > 0 ? width * static_cast<float>(m.height) / static_cast<float>(m.width) : width;
  mUi->image({bindTexture(mSelectedTex, m.name), 0}, {width, height}, {0, 1}, {1, 0});
  mUi->separator();
}

// The environment maps of the curved reflectors: both buffers, cube faces +X -X +Y -Y +Z -Z or
// the two paraboloid halves; with corrected lookups also the stored distances (alpha = radius /
// distance, bright = near).
void Viewer::envMapImages() {
  mUi->separator();
  const auto& cubes = mTaps.cubes();
  const bool paraboloid = mStats.envMap == EnvMap::Paraboloid;
  const bool distances = mStats.distanceReflectors + mStats.proxyBoxReflectors > 0;
  mUi->textf("%s maps %dx%d (%s), %s", paraboloid ? "paraboloid" : "cube", mStats.envSize,
             mStats.envSize, toString(mStats.envUpdate),
             bytesText(static_cast<double>(mStats.cubeBytes)).c_str());
  mUi->textf("%d %s rendered this frame, lookup %s: %d distance, %d box, %d off",
             mStats.cubeFacesRendered, paraboloid ? "halves" : "faces",
             toString(mStats.envCorrection), mStats.distanceReflectors,
             mStats.proxyBoxReflectors, mStats.directionReflectors);
  if (cubes.empty()) mUi->text(mStats.curvedReflectors == 0 ? "no curved reflectors" : "maps not found");
  if (mEnvTex.size() < cubes.size()) mEnvTex.resize(cubes.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(cubes.size(), 6); ++i) {
    const TappedCube& cube = cubes[i];
    const int object = cube.object;
    const std::string name = object >= 0 && object < static_cast<int>(mScene->objects.size()) &&
                                     mScene->objects[static_cast<std::size_t>(object)].node >= 0
                                 ? mScene->nodes[static_cast<std::size_t>(mScene->objects[static_cast<std::size_t>(object)].node)].name
                                 : "objects[" + std::to_string(object) + "]";
    mUi->text(std::string(cube.paraboloid ? "paraboloid map of " : "cube map of ") +
              (name.empty() ? "objects[" + std::to_string(object) + "]" : name) + " (object " +
              std::to_string(object) + ")");
    for (int k = 0; k < 2; ++k) {
      if (cube.buffers[k] == 0) continue;
      const long long drawn = cube.frames[k];
      mUi->textColored(mUi->style().textDisabled,
                       "buffer " + std::to_string(k) + (cube.looked[k] ? " (in use)" : " (spare)") +
                           ": " + (drawn == mFrameIndex ? "drawn this frame"
                                                        : "reused from frame " + std::to_string(drawn)));
      EnvSlot& slot = mEnvTex[i][static_cast<std::size_t>(k)];
      if (slot.paraboloid != cube.paraboloid) {  // another kind of texture: register anew
        if (slot.colour.valid()) mUiRenderer->unregisterTexture(slot.colour);
        if (slot.distance.valid()) mUiRenderer->unregisterTexture(slot.distance);
        slot = EnvSlot{};
        slot.paraboloid = cube.paraboloid;
      }
      envMapImage(cube, k, slot.colour, false);
      if (distances) envMapImage(cube, k, slot.distance, true);
    }
  }
}

// The traced method in place of the environment maps: it has none (the taps expect no cube
// for it, so none of another method's is shown), only its rays, BVH, buffers and trace time.
void Viewer::tracedSummary() {
  mUi->separator();
  for (const std::string& line : tracedSummaryLines(mStats)) mUi->text(line);
}

void Viewer::envMapImage(const TappedCube& cube, int k, ui::TextureId& id, bool alpha) {
  ui::ImageOptions options;
  options.ignoreAlpha = true;
  options.linearToSrgb = !alpha;
  options.alphaAsGrey = alpha;
  if (!id.valid()) {
    id = cube.paraboloid ? mUiRenderer->registerTexture2D(cube.buffers[k], options)
                         : mUiRenderer->registerCubeMap(cube.buffers[k], options);
  } else {
    mUiRenderer->updateTexture(id, cube.buffers[k]);
  }
  if (cube.paraboloid) {
    mUi->image({id, 0}, {96.0f, 48.0f}, {0, 1}, {1, 0});
  } else {
    for (int face = 0; face < 6; ++face) {
      if (face > 0) mUi->sameLine(2.0f);
      mUi->image({id, face}, {24.0f, 24.0f});
    }
  }
}

void Viewer::treePanel() {
  const glm::vec2 display(mWindow->windowSize());
  if (mUi->beginPanel("Reflection tree", placedDesc("Reflection tree"))) {
    mUi->checkbox("Show culled nodes", &mShowCulled);
    if (!mFrameOk || mStats.nodes.empty()) {
      mUi->text("no frame");
    } else {
      // Within the right column (LayoutSpace::rightShare of the window).
      const float width = std::clamp(display.x * LayoutSpace{}.rightShare - kPanelGap -
                                         2.0f * mUi->style().panelPadding.x,
                                     160.0f, 440.0f);
      const TreeLayout layout = layoutTree(mStats, mShowCulled, width, 44.0f, 40.0f);
      const glm::vec2 size(width, std::max(layout.size.y, 20.0f));
      // The diagram is drawn into a texture shown as an image item, so that it takes part in
      // the panels' order and clipping like any other item.
      const glm::vec2 uv0(0.0f, 1.0f), uv1(1.0f, 0.0f);
      mUi->image({mTreeTex, 0}, size, uv0, uv1);
      const ui::Rect area = mUi->lastItemRect();
      int hovered = -1;
      if (mUi->itemHovered() && !mUi->popupOpen()) hovered = nodeAt(layout, mMouse - area.min);
      mHoveredNode = hovered;
      // A click on a node selects it (the maps panel shows its map); elsewhere on the tree,
      // deselects.
      if (mClicked && mUi->itemHovered() && !mUi->popupOpen()) selectNode(hovered);
      drawTreeDiagram(layout, size, hovered >= 0 ? hovered : mSelectedNode);

      // The hovered node's statistics (always three lines, so the panel keeps its size).
      std::string lines[3] = {"hover a node: its reflector is outlined in the image", "", ""};
      if (mSelectedNode > 0) lines[1] = "click: " + nodeLabel(mSelectedNode) + " selected (Esc: none)";
      if (hovered >= 0) {
        const NodeStats& n = mStats.nodes[static_cast<std::size_t>(hovered)];
        const std::string& letter = layout.labels[static_cast<std::size_t>(hovered)];
        char buffer[3][200];
        if (n.reflector < 0) {
          std::snprintf(buffer[0], sizeof buffer[0], "eye: the main view, %d objects drawn", n.objectsDrawn);
          std::snprintf(buffer[1], sizeof buffer[1], "%d reflections rendered, %lld texels", mStats.reflections,
                        mStats.texelsRendered);
          std::snprintf(buffer[2], sizeof buffer[2], "frame %.2f ms gpu", n.gpuMs);
        } else if (n.status == NodeStatus::Rendered) {
          std::snprintf(buffer[0], sizeof buffer[0], "%s = %s, node %d, level %d, rendered", letter.c_str(),
                        n.name.c_str(), hovered, n.level);
          std::snprintf(buffer[1], sizeof buffer[1], "%lld texels, %d objects drawn, %s near plane", n.texels,
                        n.objectsDrawn, n.oblique ? "oblique" : "clip-plane");
          std::snprintf(buffer[2], sizeof buffer[2], "%.3f ms gpu with its subtree", n.gpuMs);
        } else {
          std::snprintf(buffer[0], sizeof buffer[0], "%s = %s, level %d", letter.c_str(), n.name.c_str(), n.level);
          std::snprintf(buffer[1], sizeof buffer[1], "culled: %s", toString(n.reason));
          buffer[2][0] = '\0';
        }
        for (int i = 0; i < 3; ++i) lines[i] = buffer[i];
      }
      for (const std::string& line : lines) mUi->text(line.empty() ? " " : line);
      mUi->textColored(mUi->style().textDisabled, "filled: rendered, ring: culled");
    }
  }
  mUi->endPanel();
}

void Viewer::drawTreeDiagram(const TreeLayout& layout, glm::vec2 size, int hovered) {
  const float scale = mOverlay.framebufferScale;
  const int width = std::max(1, static_cast<int>(std::lround(size.x * scale)));
  const int height = std::max(1, static_cast<int>(std::lround(size.y * scale)));
  if (!mTreeTexture.valid() || mTreeTexture.width() != width || mTreeTexture.height() != height) {
    auto texture = gl::Texture::create2D({width, height, 1, gl::TextureFormat::RGBA8, "viewer: reflection tree"});
    if (!texture) return;
    mTreeTexture = std::move(texture).value();
    mTreeFramebuffer = gl::Framebuffer::create("viewer: reflection tree");
    mTreeFramebuffer.attachColor(0, mTreeTexture);
    if (!mTreeFramebuffer.checkComplete()) return;
    if (!mTreeTex.valid()) {
      mTreeTex = mUiRenderer->registerTexture(mTreeTexture);
    } else {
      mUiRenderer->updateTexture(mTreeTex, mTreeTexture.id());
    }
  }

  ui::DrawList& list = mOverlay;
  list.clear();
  list.setFont(&mUi->font());
  list.displaySize = size;
  list.framebufferScale = scale;
  list.fontAtlas = &mUi->fontAtlas();
  list.setClipRect(ui::Rect{glm::vec2(0.0f), size});
  // Edges first, then the nodes over them.
  for (std::size_t i = 1; i < mStats.nodes.size(); ++i) {
    const glm::vec2 c = layout.centers[i];
    const int parent = mStats.nodes[i].parent;
    if (std::isnan(c.x) || parent < 0) continue;
    const glm::vec2 p = layout.centers[static_cast<std::size_t>(parent)];
    const bool rendered = mStats.nodes[i].status == NodeStatus::Rendered;
    list.addLine(p, c, rendered ? ui::rgba(170, 175, 185) : ui::rgba(90, 94, 102), 1.0f);
  }
  for (std::size_t i = 0; i < mStats.nodes.size(); ++i) {
    const glm::vec2 c = layout.centers[i];
    if (std::isnan(c.x)) continue;
    const NodeStats& n = mStats.nodes[i];
    const bool rendered = n.status == NodeStatus::Rendered;
    addCircle(list, c, layout.radius, rendered ? levelColor(n.level) : kCulled, rendered);
    if (static_cast<int>(i) == hovered) addCircle(list, c, layout.radius + 3.0f, ui::rgba(255, 210, 60), false);
    if (layout.radius >= 5.0f) {
      const std::string& label = layout.labels[i];
      const glm::vec2 textSize = mUi->font().measure(label);
      list.addText(c + glm::vec2(-0.5f * textSize.x, layout.radius + 1.0f), mUi->style().text, label);
    }
  }
  const ui::Color bg = mUi->style().panelBackground;
  mTreeFramebuffer.clearColor(0, glm::vec4(ui::red(bg), ui::green(bg), ui::blue(bg), 255.0f) / 255.0f);
  gl::bindFramebuffer(mTreeFramebuffer, width, height);
  mUiRenderer->render(list);
}

void Viewer::graphsPanel() {
  ui::PanelDesc desc = placedDesc("Graphs");
  // Unless the settings file says otherwise: open where the left column has room for both.
  if (!mPanelsCollapsed.count("Graphs")) desc.startCollapsed = mWindow->windowSize().y < 900;
  if (mUi->beginPanel("Graphs", desc)) {
    char overlay[64];
    const std::vector<float> frame = toVector(mFrameMs), gpu = toVector(mGpuMs);
    std::snprintf(overlay, sizeof overlay, "%.1f ms cpu / %.1f gpu", frame.empty() ? 0.0f : frame.back(),
                  gpu.empty() ? 0.0f : gpu.back());
    ui::PlotDesc plot;
    plot.min = 0.0f;
    plot.second = gpu;
    plot.overlay = overlay;
    plot.size = {220.0f, 50.0f};
    mUi->plotLines("frame ms", frame, plot);
    for (std::size_t l = 0; l < std::min<std::size_t>(mPerLevel.size(), 4); ++l) {
      const std::vector<float> values = toVector(mPerLevel[l]);
      ui::PlotDesc p;
      p.min = 0.0f;
      p.size = {220.0f, 30.0f};
      std::snprintf(overlay, sizeof overlay, "%.0f", values.empty() ? 0.0f : values.back());
      p.overlay = overlay;
      mUi->plotLines("level " + std::to_string(l + 1) + " reflections", values, p);
    }
    const std::vector<float> texels = toVector(mTexels), memory = toVector(mTextureMb);
    ui::PlotDesc t;
    t.min = 0.0f;
    t.size = {220.0f, 36.0f};
    std::snprintf(overlay, sizeof overlay, "%.2f M", texels.empty() ? 0.0f : texels.back());
    t.overlay = overlay;
    mUi->plotLines("texels (M)", texels, t);
    std::snprintf(overlay, sizeof overlay, "%.1f MiB", memory.empty() ? 0.0f : memory.back());
    t.overlay = overlay;
    mUi->plotLines("texture memory", memory, t);
  }
  mUi->endPanel();
}

void Viewer::referencePanel() {
  if (!mReference.running() && !mReferenceResult) return;
  if (mUi->beginPanel("Reference", placedDesc("Reference"))) {
    if (mReference.running()) {
      const float f = std::clamp(mReference.progress(), 0.0f, 1.0f);
      mUi->textf("ray tracing... %d%%", static_cast<int>(f * 100.0f + 0.5f));
      const float width = 220.0f;
      if (f > 0.0f) solidBox({width * f, 10.0f}, mUi->style().sliderGrab);
      if (f < 1.0f) {
        if (f > 0.0f) mUi->sameLine(0.0f);
        solidBox({width * (1.0f - f), 10.0f}, mUi->style().frame);
      }
    }
    if (mReferenceResult) {
      const Comparison& c = mReferenceResult->comparison;
      mUi->textf("PSNR all pixels     %.1f dB", c.all.psnr);
      if (c.masked && c.masked->pixels > 0) {
        mUi->textf("PSNR reflective     %.1f dB (%zu px)", c.masked->psnr, c.masked->pixels);
      } else {
        mUi->text("no reflective pixels");
      }
      mUi->textf("traced in %.2f s", mReferenceResult->seconds);
      int view = static_cast<int>(mReferenceView);
      if (mUi->combo("Show", &view, {"render", "side by side", "difference"}))
        mReferenceView = static_cast<ReferenceView>(view);
    }
  }
  mUi->endPanel();
}

void Viewer::benchPanel() {
  if (!mBenchPending && !mBench.started()) return;
  if (mUi->beginPanel("Bench", placedDesc("Bench"))) {
    if (mBenchPending) {
      mUi->textf("tracing its reference of this view: %.0f%%",
                 100.0f * std::clamp(mBenchReference.progress(), 0.0f, 1.0f));
    } else {
      mUi->textf("%zu of %zu configurations%s", mBench.done(), mBench.total(),
                 mBench.running() ? " (one per frame)" : "");
      if (mBenchReferenceResult)
        mUi->textColored(mUi->style().textDisabled,
                         "PSNR: reflective pixels against the ray tracer at depth " +
                             std::to_string(mBenchReferenceResult->depth));
      const glm::vec2 chart(mBenchChartSize);
      if (mBenchChartTex.valid()) mUi->image({mBenchChartTex, 0}, chart);
      // The rows under the chart, numbered as its legend; at most kRows lines tall, the rest
      // scrolled to with the wheel over them.
      constexpr int kRows = 8;
      const float line = mUi->font().lineHeight() + mUi->style().itemSpacing.y;
      const int shown = std::clamp(static_cast<int>(mBench.rows().size()), 1, kRows);
      mUi->beginScrollRegion("rows", {std::max(chart.x, 320.0f), line * static_cast<float>(shown)});
      int number = 0;
      for (const bench::BenchRow& row : mBench.rows()) {
        ++number;
        if (std::isfinite(row.psnr)) {
          mUi->textf("%2d %s %-28s %8.2f ms %6.1f dB", number, row.pareto ? "*" : " ",
                     row.config.c_str(), row.cpuMs.median, row.psnr);
        } else {
          mUi->textColored(ui::rgba(255, 120, 110),
                           std::to_string(number) + " " + row.config + ": failed");
        }
      }
      mUi->endScrollRegion();
      mUi->textColored(mUi->style().textDisabled,
                       mBench.rows().size() > kRows ? "* Pareto front; wheel: more rows; B: bench again"
                                                    : "* Pareto front; B: bench again");
    }
  }
  mUi->endPanel();
}

void Viewer::messagesPanel() {
  const auto now = std::chrono::steady_clock::now();
  // Scripts run faster than the clock: their messages last 150 frames instead.
  std::erase_if(mMessages, [&](const Message& m) {
    return mScript ? mFrameIndex > m.frame + 150 : m.until < now;
  });
  if (mMessages.empty()) return;
  if (mUi->beginPanel("Messages", placedDesc("Messages"))) {
    for (const Message& m : mMessages) {
      if (m.error) {
        mUi->textColored(ui::rgba(255, 120, 110), m.text);
      } else {
        mUi->text(m.text);
      }
    }
  }
  mUi->endPanel();
}

}  // namespace specula::app
