// Viewer: `specula view`, the interactive window. Owns the window, the scene and its renderer,
// the overlay, the cameras, the reference job and the script; one frame = input, settings,
// render, panels, present. view_viewer.cpp has the loop and the actions, view_panels.cpp the
// overlay's panels. App-only (GLFW through app/window.h).
#pragma once

#include <array>
#include <chrono>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_common.h"
#include "app/view_bench.h"
#include "app/view_camera.h"
#include "app/view_gl.h"
#include "app/view_layout.h"
#include "app/view_reference.h"
#include "app/view_script.h"
#include "app/view_tree.h"
#include "app/window.h"
#include "core/gl/context.h"
#include "core/gl/framebuffer.h"
#include "core/gl/texture.h"
#include "core/render/frame/curved_budget.h"
#include "core/render/frame/render_settings.h"
#include "core/render/frame/settings_io.h"
#include "core/render/scene_renderer.h"
#include "core/scene/scene.h"
#include "ui/draw_list.h"
#include "ui/gl/gl_renderer.h"
#include "ui/ui.h"

namespace specula::app {

struct ViewerOptions {
  std::string scene;         // "" = the settings file's scene, else the default scene
  std::string size;          // "WxH"; "" = the settings file's size, else 1280x720
  std::string scriptPath;    // --script
  std::string settingsPath;  // --settings
  std::string outDir;        // --out-dir: where screenshots go ("" = the current folder)
  int camera = -1;           // --camera N
  float time = 0.0f;         // --time
  bool timeGiven = false;
  RenderSettingOptions settings;  // --depth, --curved, ...: over the settings file's
};

// Runs the viewer; returns the process exit code (0, 1 = no display or a failure, 2 = bad input).
int runViewer(const ViewerOptions& options);

enum class ReferenceView { Render, SideBySide, Difference };

// The viewer's panels, by title (their ids), in the order of the columns they stack in.
inline constexpr std::array<const char*, 8> kPanelTitles = {
    "Settings", "Graphs", "Reference", "Bench", "Keys (F1)", "Messages", "Reflection maps",
    "Reflection tree"};

class Viewer {
 public:
  Viewer() = default;
  ~Viewer();
  int run(const ViewerOptions& options);

 private:
  struct Message {
    std::string text;
    bool error = false;
    std::chrono::steady_clock::time_point until;
    long long frame = 0;  // mFrameIndex when it was posted
  };
  struct ShotRequest {
    std::string path;    // "" = a timestamped name in mOutDir
    int scriptLine = 0;  // > 0: asked by the script, whose failure ends the viewer
  };

  // ---- Set-up and scene (view_viewer.cpp) --------------------------------------------------
  // After a script run: the frame count and the median whole-frame time and rate (stdout).
  void printFrameSummary() const;
  Status loadInitial(const ViewerOptions& options, glm::ivec2& windowSize);
  Status initGraphics(glm::ivec2 windowSize);
  // Makes a renderer for `scene` and, when that works, replaces the current scene.
  Status adoptScene(std::unique_ptr<Scene> scene);
  void openScene(const std::string& path);  // a drop or `open`: failures leave the old scene
  void resetCamera(int gltfCamera);
  void selectCamera(int index);

  // ---- One frame -----------------------------------------------------------------------------
  void frame();
  void runScriptStep(WindowInput& input);
  // The frames `hold` and `resize` take; false once the script may go on.
  bool scriptBusy(WindowInput& input);
  Status runCommand(const ScriptCommand& command, WindowInput& input);
  Status runSetCommand(const std::string& name, const std::string& value);  // `set`
  // The mouse, key and window verbs; `handled` is false for any other.
  Status runInputCommand(const ScriptCommand& c, WindowInput& input, bool& handled);
  void handleKey(const KeyEvent& key);
  void handleMouse(const WindowInput& input, float seconds);
  void renderScene();
  void takeScreenshot(const ShotRequest& request);
  void takeWindowShot();
  void scriptFailed(int line, const std::string& what);
  void startReference(int depth = -1);  // -1: the frame's depth
  void pollReference();
  void present();
  void recordHistory();
  // The live bench (app/view_bench.h): started once the reference of this view exists.
  void requestBench(const std::string& csvPath, int scriptLine);
  // Whether `outcome` is the reference the bench compares with: of this view, size and time,
  // `depth` bounces.
  bool referenceMatchesView(const std::optional<ReferenceOutcome>& outcome, int depth) const;
  int benchReferenceDepth() const;
  std::filesystem::path benchCsvPath() const;  // mBenchCsv under mOutDir
  void benchFailed(const std::string& what);   // a script failure or a message
  void startBench();
  void stepBench();
  // The bench chart's size in logical pixels, from the window's: the Bench panel is as wide.
  glm::ivec2 benchChartSize() const;
  void redrawBenchChart();

  // ---- Panels (view_panels.cpp) --------------------------------------------------------------
  void drawPanels();
  void settingsPanel();
  void frameSummary();           // the scene, the frame's numbers, the render plan
  void settingWidgets();         // one widget per field of the settings table
  void settingWidget(const SettingField& field);  // its slider, checkbox or combo
  // Per field of the table, the note beside its widget: "= VALUE" in effect where it differs
  // from the one set, "(no effect)", or "".
  std::vector<std::string> settingNotes(const RenderSettings& drawn) const;
  void cameraAndTimeWidgets();   // camera mode, glTF camera, animation time
  void helpPanel();
  void mapsPanel();
  void planarMapImages();  // the reflection maps (textures for traditional) of the last frame
  void envMapImages();     // the curved reflectors' environment maps
  void tracedSummary();    // the traced method's rays, BVH and buffers (it has no maps)
  void selectedMapImage();  // the map the selected tree node's reflection was drawn from
  // "node 3 (B = mirror_left)": a FrameStats node as the inspector's labels name it.
  std::string nodeLabel(int node) const;
  // Selects FrameStats node `node` of the last frame (<= 0: deselects): its path from the eye
  // is what the renderer resolves in the following frames' trees.
  void selectNode(int node);
  // Shows buffer k of `cube` (its colour, or with `alpha` the stored distances) through `id`.
  void envMapImage(const TappedCube& cube, int k, ui::TextureId& id, bool alpha);
  void treePanel();
  void graphsPanel();
  void referencePanel();
  void benchPanel();
  void messagesPanel();
  // The column layout of this frame's panels (app/view_layout.h) from last frame's sizes, and
  // the description each panel is begun with: its place, and its collapsed state restored.
  void layoutPanels();
  ui::PanelDesc placedDesc(const std::string& title) const;
  // Draws the tree into mTreeTexture (size: logical pixels of the image item).
  void drawTreeDiagram(const TreeLayout& layout, glm::vec2 size, int hovered);
  void solidBox(glm::vec2 size, ui::Color color);  // a solid rectangle item (bars, spacers)

  void message(const std::string& text, bool error = false);
  SettingsFile currentSettingsFile() const;
  ui::TextureId bindTexture(ui::TextureId& slot, std::uint32_t glName);
  glm::ivec2 renderSize() const;

  // Window and GL. Declaration order is destruction order in reverse: GL objects go before the
  // adopted context, which goes before the window that owns the real context.
  std::unique_ptr<Window> mWindow;
  std::unique_ptr<gl::Context> mContext;
  std::optional<ui::Ui> mUi;
  std::unique_ptr<ui::GlRenderer> mUiRenderer;
  std::unique_ptr<Scene> mScene;
  std::unique_ptr<SceneRenderer> mRenderer;
  RendererTaps mTaps;
  ImageTexture mFallbackScene;  // the frame read back when the taps find no texture
  ImageTexture mRefRender, mRefImage, mRefDiff;
  ReferenceJob mReference;

  // Textures known to the overlay.
  ui::TextureId mSceneTex, mFallbackTex, mRefRenderTex, mRefImageTex, mRefDiffTex;
  std::vector<ui::TextureId> mMapTex;
  ui::TextureId mSelectedTex;  // the selected node's map
  // Per tapped environment map, both buffers: the colour and (corrected lookups) the distances
  // in alpha, registered as cube maps or 2D paraboloid textures.
  struct EnvSlot {
    ui::TextureId colour, distance;
    bool paraboloid = false;
  };
  std::vector<std::array<EnvSlot, 2>> mEnvTex;

  // Settings and state.
  RenderSettings mSettings;
  CurvedBudget mCurvedBudget;  // curved auto: maps instead once traced frames are over budget
  CurvedMethod mDrawnCurved = CurvedMethod::Auto;  // the last frame's, as requested or swapped
  CameraRig mRig;
  glm::vec3 mSceneCenter{0.0f};
  float mSceneRadius = 1.0f;
  int mCameraIndex = -1;       // the glTF camera last chosen, -1 = none
  bool mFollowCamera = false;  // the view is that camera's (it moves with animation)
  float mTime = 0.0f;
  float mDuration = 0.0f;      // longest animation, seconds
  bool mPlaying = false;
  bool mExr = false;
  bool mShowPanels = true;
  bool mShowHelp = false;
  bool mShowCulled = true;
  std::map<std::string, LayoutPlace> mPlaces;     // this frame's panel places by title
  float mMiddleRoom = 0.0f;                       // the middle column's width this frame
  std::map<std::string, bool> mPanelsCollapsed;  // from the settings file, until first drawn
  // settingNotes() for the settings set and drawn (valid until they or the scene change).
  struct SettingNotes {
    RenderSettings set, drawn;
    std::vector<std::string> notes;
    bool valid = false;
  };
  SettingNotes mSettingNotes;
  ReferenceView mReferenceView = ReferenceView::Render;
  std::optional<ReferenceOutcome> mReferenceResult;
  std::string mOutDir;

  // The frame.
  bool mFrameOk = false;
  FrameStats mStats;
  View mView;
  std::string mRenderError;
  int mHoveredNode = -1;
  // The selected reflection (a click in the tree panel, `select-node`): its reflectors from
  // the eye (empty: none), and the node that is in this frame's tree (-1: not rendered now).
  NodePath mSelectedPath;
  int mSelectedNode = -1;
  bool mClicked = false;  // the left button went down this frame (the tree panel's selection)
  glm::vec2 mMouse{-1e30f};  // this frame's, logical pixels (the script's when it set one)
  std::vector<ShotRequest> mScreenshotRequests;
  ShotRequest mWindowShot;  // path "" = none this frame
  bool mReferenceRequested = false;
  std::chrono::steady_clock::time_point mLastFrame;
  float mFrameSeconds = 0.0f;
  // Wall-clock milliseconds from one frame's start to the next's (the whole frame: render,
  // panels, presentation, swap), for the summary a script run prints when it quits.
  std::vector<double> mWallMs;
  long long mFrameIndex = 0;
  ui::DrawList mBackground;  // the scene image and the hovered reflector, under the panels
  ui::DrawList mOverlay;     // the tree diagram, drawn into mTreeTexture
  gl::Texture mTreeTexture;
  gl::Framebuffer mTreeFramebuffer;
  ui::TextureId mTreeTex;
  std::vector<Message> mMessages;

  // History for the graphs (oldest first).
  static constexpr std::size_t kHistory = 240;
  std::deque<float> mFrameMs, mGpuMs, mTexels, mTextureMb;
  std::vector<std::deque<float>> mPerLevel;

  // Live bench.
  LiveBench mBench;
  bool mBenchPending = false;  // asked for; waits for the reference of this view
  // The bench's own reference, one bounce deeper than the view: traced beside the user's
  // (mReference), which it never replaces; the user's is used when it is the same.
  ReferenceJob mBenchReference;
  std::optional<ReferenceOutcome> mBenchReferenceResult;
  std::string mBenchCsv;       // where its rows go when it ends ("" = nowhere)
  int mBenchScriptLine = 0;    // > 0: asked by the script, whose failure ends the viewer
  ImageTexture mBenchChart;
  ui::TextureId mBenchChartTex;
  glm::ivec2 mBenchChartSize{0};  // what mBenchChart was drawn at

  // Script.
  std::optional<Script> mScript;
  bool mScriptWaitBench = false;
  std::size_t mScriptNext = 0;
  long long mScriptWait = 0;
  bool mScriptWaitReference = false;
  std::optional<glm::vec2> mScriptMouse;
  int mScriptHeldKey = -1;       // `hold`: the key held through the next mScriptHeldFrames
  long long mScriptHeldFrames = 0;
  std::optional<glm::ivec2> mScriptResize;  // `resize`: the size the script waits for
  int mScriptResizeLine = 0;
  int mScriptResizeFrames = 0;   // frames waited for it so far
  bool mQuit = false;
  int mExitCode = 0;
};

// The keys and mouse actions the help panel and README list: {keys, what they do}.
const std::vector<std::pair<std::string, std::string>>& viewerKeyHelp();

}  // namespace specula::app
