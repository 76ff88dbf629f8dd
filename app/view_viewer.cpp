// The viewer's set-up, frame loop, input, script and actions (see view_viewer.h). The panels are
// in view_panels.cpp.
//
// Sections: set-up · scenes and cameras · the frame · script · keys and mouse · screenshots ·
// reference · presenting.
#include "app/view_viewer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/cli_common.h"
#include "app/view_screenshot.h"
#include "core/base/file_check.h"
#include "core/base/log.h"
#include "core/base/message_text.h"
#include "core/base/text_file.h"
#include "core/image/image_io.h"
#include "core/scene/gltf_loader.h"

namespace specula::app {
namespace {

namespace fs = std::filesystem;

constexpr ui::ImageOptions kLinearImage{.ignoreAlpha = true, .linearToSrgb = true};
// The frame itself: it covers the window, so nothing under it needs clearing or blending.
constexpr ui::ImageOptions kFrameImage{.ignoreAlpha = true, .linearToSrgb = true, .opaque = true};

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

float longestAnimation(const Scene& scene) {
  float d = 0.0f;
  for (const Animation& a : scene.animations) d = std::max(d, a.duration);
  return d;
}

// `image` fitted into `area` keeping its aspect, centred.
ui::Rect fitRect(glm::vec2 image, const ui::Rect& area) {
  if (image.x <= 0.0f || image.y <= 0.0f || area.empty()) return area;
  const float scale = std::min(area.width() / image.x, area.height() / image.y);
  const glm::vec2 size = image * scale;
  const glm::vec2 min = area.center() - 0.5f * size;
  return ui::Rect{min, min + size};
}

// The overlay's input: window size, mouse, the keys it uses, typed text. `deltaTime` 0: scripts
// count tooltip delays in frames.
ui::Input overlayInput(const WindowInput& input, glm::ivec2 windowSize, glm::ivec2 fbSize,
                       float deltaTime) {
  ui::Input uiInput;
  uiInput.displaySize = glm::vec2(windowSize);
  uiInput.framebufferScale = windowSize.x > 0 ? static_cast<float>(fbSize.x) / static_cast<float>(windowSize.x) : 1.0f;
  uiInput.deltaTime = deltaTime;
  uiInput.mousePos = input.mouse;
  for (int b = 0; b < 3; ++b) {
    uiInput.mouseDown[static_cast<std::size_t>(b)] = input.buttons[b];
    uiInput.mousePressed[static_cast<std::size_t>(b)] = input.pressed[b];
  }
  uiInput.wheel = input.wheel;
  uiInput.shift = input.shift;
  uiInput.ctrl = input.ctrl;
  uiInput.text = input.text;
  for (const KeyEvent& k : input.keys) {
    switch (k.key) {
      case GLFW_KEY_TAB: uiInput.pressKey(ui::Key::Tab); break;
      case GLFW_KEY_ENTER: case GLFW_KEY_KP_ENTER: uiInput.pressKey(ui::Key::Enter); break;
      case GLFW_KEY_ESCAPE: uiInput.pressKey(ui::Key::Escape); break;
      case GLFW_KEY_LEFT: uiInput.pressKey(ui::Key::Left); break;
      case GLFW_KEY_RIGHT: uiInput.pressKey(ui::Key::Right); break;
      case GLFW_KEY_UP: uiInput.pressKey(ui::Key::Up); break;
      case GLFW_KEY_DOWN: uiInput.pressKey(ui::Key::Down); break;
      case GLFW_KEY_BACKSPACE: uiInput.pressKey(ui::Key::Backspace); break;
      default: break;
    }
  }
  return uiInput;
}

// The fly keys held (WASD, Q down, E up) as a direction in view space.
glm::vec3 flyDirection(const std::vector<int>& heldKeys) {
  glm::vec3 move(0.0f);
  for (int key : heldKeys) {
    if (key == GLFW_KEY_W) move.z -= 1.0f;
    if (key == GLFW_KEY_S) move.z += 1.0f;
    if (key == GLFW_KEY_A) move.x -= 1.0f;
    if (key == GLFW_KEY_D) move.x += 1.0f;
    if (key == GLFW_KEY_Q) move.y -= 1.0f;
    if (key == GLFW_KEY_E) move.y += 1.0f;
  }
  return move;
}

}  // namespace

int runViewer(const ViewerOptions& options) {
  Viewer viewer;
  return viewer.run(options);
}

// ---------------------------------------------------------------------------------------------
// Set-up

Viewer::~Viewer() {
  // The reference threads hold no GL; stop them before anything else goes.
  mReference.cancel();
  mBenchReference.cancel();
}

int Viewer::run(const ViewerOptions& options) {
  if (!options.scriptPath.empty()) {
    auto script = readScript(options.scriptPath);
    if (!script) {
      std::fprintf(stderr, "specula: %s\n", script.error().message.c_str());
      return kExitBadInput;
    }
    mScript = std::move(script).value();
  }
  mOutDir = options.outDir;
  std::error_code ec;
  if (!mOutDir.empty() && !fs::is_directory(mOutDir, ec)) {
    std::fprintf(stderr, "specula: --out-dir %s: not a folder\n",
                 printableForMessage(mOutDir).c_str());
    return kExitBadInput;
  }
  glm::ivec2 windowSize(1280, 720);
  if (Status loaded = loadInitial(options, windowSize); !loaded) {
    std::fprintf(stderr, "specula: %s\n", loaded.error().message.c_str());
    return kExitBadInput;
  }
  if (Status graphics = initGraphics(windowSize); !graphics) {
    std::fprintf(stderr, "specula: %s\n", graphics.error().message.c_str());
    return kExitFailure;
  }
  // The initial camera (it needs the scene only, but glTF cameras follow the scene's time).
  if (mCameraIndex >= 0) selectCamera(mCameraIndex);
  mLastFrame = std::chrono::steady_clock::now();
  while (!mQuit && !mWindow->shouldClose()) frame();
  if (mScript) printFrameSummary();
  return mExitCode;
}

void Viewer::printFrameSummary() const {
  // The first frames compile shaders and converge the environment maps: leave out a fifth.
  if (mWallMs.size() < 5) return;
  std::vector<double> steady(mWallMs.begin() + static_cast<std::ptrdiff_t>(mWallMs.size() / 5),
                             mWallMs.end());
  std::sort(steady.begin(), steady.end());
  const double median = steady[steady.size() / 2];
  std::printf("viewer: %zu frames, first %.1f ms, median of the last %zu %.1f ms (%.1f fps)\n",
              mWallMs.size() + 1, mWallMs.front(), steady.size(), median,
              median > 0.0 ? 1000.0 / median : 0.0);
}

Status Viewer::loadInitial(const ViewerOptions& options, glm::ivec2& windowSize) {
  // The defaults of `specula render` (RenderSettings{}), so that the viewer and the CLI start
  // from the same image; then the settings file's, then the options given on the command line.
  mSettings = RenderSettings{};
  std::optional<SettingsFile> file;
  if (!options.settingsPath.empty()) {
    auto read = readSettingsFile(options.settingsPath);
    if (!read) return read.error();
    file = std::move(read).value();
    mSettings = file->settings;
    mPanelsCollapsed = file->panelsCollapsed;
  }
  if (Status set = options.settings.apply(mSettings); !set) return set;
  std::string path = options.scene;
  if (path.empty() && file && file->scene) path = *file->scene;
  if (path.empty()) {
    auto found = findDefaultScene();
    if (!found) return found.error();
    path = *found;
  }
  auto scene = loadScene(path);
  if (!scene) return scene.error();
  mScene = std::make_unique<Scene>(std::move(scene).value());
  mDuration = longestAnimation(*mScene);
  mTime = options.timeGiven ? options.time : (file && file->time ? *file->time : 0.0f);
  mScene->setTime(mTime);

  if (!options.size.empty()) {
    auto size = parseSize(options.size);
    if (!size) return size.error();
    windowSize = {size->width, size->height};
  } else if (file) {
    windowSize = {mSettings.width, mSettings.height};
  }

  glm::vec3 lo, hi;
  mScene->worldBounds(lo, hi);
  mSceneCenter = 0.5f * (lo + hi);
  mSceneRadius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  const int cameras = static_cast<int>(mScene->cameras.size());
  if (options.camera >= cameras)
    return makeError("--camera " + std::to_string(options.camera) + ": the scene has " +
                     std::to_string(cameras) + " camera(s)");
  if (options.camera >= 0) {
    mCameraIndex = options.camera;
  } else if (file && file->view) {
    mRig.reset(*file->view, mSceneCenter, mSceneRadius);
  } else if (cameras > 0) {
    mCameraIndex = 0;
  } else {
    mRig.reset(frameBounds(*mScene, static_cast<float>(windowSize.x) / static_cast<float>(windowSize.y)),
               mSceneCenter, mSceneRadius);
  }
  return Ok{};
}

Status Viewer::initGraphics(glm::ivec2 windowSize) {
  WindowDesc desc;
  desc.width = windowSize.x;
  desc.height = windowSize.y;
  desc.title = "Specula - " + fs::path(mScene->sourcePath).filename().string();
  desc.vsync = !mScript;  // scripts run as fast as they can
  auto window = Window::create(desc);
  if (!window) return window.error();
  mWindow = std::move(window).value();
  auto context = gl::Context::adoptCurrent();
  if (!context) return context.error();
  mContext = std::move(context).value();
  auto ui = ui::Ui::create();
  if (!ui) return ui.error();
  mUi.emplace(std::move(ui).value());
  auto uiRenderer = ui::GlRenderer::create(mUi->fontAtlas());
  if (!uiRenderer) return uiRenderer.error();
  mUiRenderer = std::move(uiRenderer).value();
  auto renderer = SceneRenderer::create(*mScene);
  if (!renderer) return renderer.error();
  mRenderer = std::move(renderer).value();
  return Ok{};
}

// ---------------------------------------------------------------------------------------------
// Scenes and cameras

Status Viewer::adoptScene(std::unique_ptr<Scene> scene) {
  auto renderer = SceneRenderer::create(*scene);
  if (!renderer) return renderer.error();
  mReference.cancel();
  mReferenceResult.reset();
  mBenchReference.cancel();
  mBenchReferenceResult.reset();
  mBenchPending = false;
  mBench.forgetScene();
  mSettingNotes.valid = false;  // they were about the old scene
  mReferenceView = ReferenceView::Render;
  mHoveredNode = -1;
  mSelectedPath.clear();  // node paths are the old scene's object indices
  mSelectedNode = -1;
  mRenderer = std::move(renderer).value();  // the old renderer's GL objects go first
  mMessages.clear();                         // they were about the old scene
  mScene = std::move(scene);
  mCurvedBudget.reset();
  mDuration = longestAnimation(*mScene);
  mTime = 0.0f;
  mPlaying = false;
  mScene->setTime(0.0f);
  glm::vec3 lo, hi;
  mScene->worldBounds(lo, hi);
  mSceneCenter = 0.5f * (lo + hi);
  mSceneRadius = std::max(0.5f * glm::length(hi - lo), 1e-6f);
  mWindow->setTitle("Specula - " + fs::path(mScene->sourcePath).filename().string());
  resetCamera(mScene->cameras.empty() ? -1 : 0);
  return Ok{};
}

void Viewer::openScene(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext != ".gltf" && ext != ".glb") {
    message("Could not open " + path + ": not a glTF file (.gltf or .glb); the scene stays as it was", true);
    return;
  }
  auto scene = loadScene(path);
  if (!scene) {
    message("Could not open " + path + ": " + scene.error().message + "; the scene stays as it was", true);
    return;
  }
  if (Status adopted = adoptScene(std::make_unique<Scene>(std::move(scene).value())); !adopted) {
    message("Could not open " + path + ": " + adopted.error().message + "; the scene stays as it was", true);
    return;
  }
  message("Opened " + path);
}

void Viewer::resetCamera(int gltfCamera) {
  if (gltfCamera >= 0) {
    selectCamera(gltfCamera);
    return;
  }
  mCameraIndex = -1;
  mFollowCamera = false;
  const glm::ivec2 size = renderSize();
  const float aspect = size.y > 0 ? static_cast<float>(size.x) / static_cast<float>(size.y) : 1.0f;
  mRig.reset(frameBounds(*mScene, aspect), mSceneCenter, mSceneRadius);
}

void Viewer::selectCamera(int index) {
  const int count = static_cast<int>(mScene->cameras.size());
  if (count == 0) {
    message("The scene has no glTF cameras");
    return;
  }
  mCameraIndex = ((index % count) + count) % count;
  mFollowCamera = true;
  mRig.reset(mScene->cameraView(mCameraIndex), mSceneCenter, mSceneRadius);
}

glm::ivec2 Viewer::renderSize() const { return mWindow ? mWindow->framebufferSize() : glm::ivec2(0); }

void Viewer::message(const std::string& text, bool error) {
  std::fprintf(stderr, "specula view: %s\n", text.c_str());
  const auto now = std::chrono::steady_clock::now();
  mMessages.push_back({text, error, now + std::chrono::seconds(error ? 12 : 5), mFrameIndex});
  if (mMessages.size() > 6) mMessages.erase(mMessages.begin());
}

// ---------------------------------------------------------------------------------------------
// The frame

void Viewer::frame() {
  const auto now = std::chrono::steady_clock::now();
  // Scripts advance time by a fixed step, so that a scripted animation or flight gives the same
  // frames however fast the machine is.
  if (mFrameIndex > 0)
    mWallMs.push_back(std::chrono::duration<double, std::milli>(now - mLastFrame).count());
  mFrameSeconds = mScript ? 1.0f / 30.0f : std::min(std::chrono::duration<float>(now - mLastFrame).count(), 0.25f);
  mLastFrame = now;
  ++mFrameIndex;

  mWindow->pollEvents();
  WindowInput input = mWindow->takeInput();
  if (mScript) {
    // The script's mouse only (mouse, click, wheel): a run gives the same frames wherever the
    // real pointer is.
    input.mouseDelta = glm::vec2(0.0f);
    for (int b = 0; b < 3; ++b) input.buttons[b] = input.pressed[b] = false;
    input.wheel = 0.0f;
    runScriptStep(input);
    input.mouse = mScriptMouse.value_or(glm::vec2(-1e30f));
  }
  if (mQuit) return;
  mMouse = input.mouse;
  mClicked = input.pressed[0];
  if (!input.drops.empty()) {
    if (input.drops.size() > 1) message("Several files dropped: opening the first");
    openScene(input.drops.front());
  }

  const ui::Input uiInput = overlayInput(input, mWindow->windowSize(), mWindow->framebufferSize(),
                                         mScript ? 0.0f : mFrameSeconds);
  const bool uiHadKeyboard = mUi->wantsKeyboard();
  mUi->beginFrame(uiInput);

  // The viewer's keys and camera, unless the overlay has the keyboard or the mouse.
  if (!uiHadKeyboard && !mUi->wantsKeyboard()) {
    for (const KeyEvent& k : input.keys) handleKey(k);
    mRig.fly(flyDirection(input.heldKeys), mFrameSeconds, input.shift);
  }
  if (!mUi->wantsMouse()) handleMouse(input, mFrameSeconds);

  if (mPlaying && mDuration > 0.0f) mTime = std::fmod(mTime + mFrameSeconds, mDuration);
  renderScene();
  pollReference();
  if (mReferenceRequested) startReference();
  mReferenceRequested = false;
  stepBench();
  recordHistory();

  drawPanels();
  present();
  takeWindowShot();
  mWindow->swapBuffers();
}

void Viewer::renderScene() {
  const glm::ivec2 size = renderSize();
  mFrameOk = false;
  if (size.x <= 0 || size.y <= 0) return;  // minimised
  if (mScene->time != mTime) mScene->setTime(mTime);
  if (!mRig.exact()) mFollowCamera = false;
  if (mFollowCamera && mCameraIndex >= 0)
    mRig.reset(mScene->cameraView(mCameraIndex), mSceneCenter, mSceneRadius);
  mView = mRig.view();
  mSettings.width = size.x;
  mSettings.height = size.y;
  const RenderSettings settings = mCurvedBudget.apply(mSettings);
  mDrawnCurved = settings.curved;
  mRenderer->selectNode(mSelectedPath);
  mRenderer->setMapsInspected(mShowPanels);  // the maps panel shows this frame's maps only
  if (Status drawn = mRenderer->draw(*mScene, mView, settings); !drawn) {
    if (drawn.error().message != mRenderError) message("Render failed: " + drawn.error().message, true);
    mRenderError = drawn.error().message;
    return;
  }
  mRenderError.clear();
  mFrameOk = true;
  mStats = mRenderer->lastStats();
  mCurvedBudget.observe(mSettings, mStats);
  mTaps.update(*mRenderer, mFrameIndex);
  mSelectedNode = mTaps.selectedNode();
  if (mTaps.sceneColor().name == 0) {
    if (Status set = mFallbackScene.set(mRenderer->readColor(), "viewer frame"); set) {
      bindTexture(mFallbackTex, mFallbackScene.texture().id());
    }
  }
  std::vector<ShotRequest> requests;
  requests.swap(mScreenshotRequests);
  for (const ShotRequest& r : requests) takeScreenshot(r);
}

void Viewer::recordHistory() {
  if (!mFrameOk) return;
  auto push = [](std::deque<float>& d, double v) {
    d.push_back(static_cast<float>(v));
    while (d.size() > kHistory) d.pop_front();
  };
  push(mFrameMs, mStats.cpuMs);
  push(mGpuMs, mStats.gpuMs);
  push(mTexels, static_cast<double>(mStats.texelsRendered) / 1e6);
  push(mTextureMb, static_cast<double>(mStats.textureBytes) / (1024.0 * 1024.0));
  const std::size_t levels = mStats.reflectionsPerLevel.size();
  if (mPerLevel.size() < levels) mPerLevel.resize(levels);
  for (std::size_t l = 0; l < mPerLevel.size(); ++l)
    push(mPerLevel[l], l < levels ? mStats.reflectionsPerLevel[l] : 0);
}

// ---------------------------------------------------------------------------------------------
// Script

void Viewer::scriptFailed(int line, const std::string& what) {
  std::fprintf(stderr, "specula: %s:%d: %s\n", mScript->path.c_str(), line, what.c_str());
  mExitCode = kExitFailure;
  mQuit = true;
}

bool Viewer::scriptBusy(WindowInput& input) {
  if (mScriptHeldFrames > 0) {
    --mScriptHeldFrames;
    input.heldKeys.push_back(mScriptHeldKey);
    return true;
  }
  if (mScriptResize) {
    const glm::ivec2 size = mWindow->windowSize();
    // The window system applies a resize after a round trip or a few; one that has not after
    // this many frames refused it (or gave another size).
    constexpr int kResizeFrames = 300;
    if (size != *mScriptResize && ++mScriptResizeFrames < kResizeFrames) return true;
    const glm::ivec2 wanted = *mScriptResize;
    mScriptResize.reset();
    if (size != wanted) {
      scriptFailed(mScriptResizeLine,
                   "resize " + std::to_string(wanted.x) + " " + std::to_string(wanted.y) +
                       ": the window stayed " + std::to_string(size.x) + "x" +
                       std::to_string(size.y) + " (the window system refused the size)");
    }
    // This frame is drawn at the new size; the next command sees a window drawn at it.
    return true;
  }
  return false;
}

void Viewer::runScriptStep(WindowInput& input) {
  if (scriptBusy(input)) return;
  if (mScriptWaitReference) {
    if (mReference.running()) return;
    mScriptWaitReference = false;
  }
  if (mScriptWaitBench) {
    if (mBenchPending || mBench.running()) return;
    mScriptWaitBench = false;
  }
  if (mScriptWait > 0) {
    --mScriptWait;
    return;
  }
  if (mScriptNext >= mScript->commands.size()) return;
  const ScriptCommand& command = mScript->commands[mScriptNext++];
  if (Status status = runCommand(command, input); !status) scriptFailed(command.line, status.error().message);
}

// `set NAME VALUE`: a render setting from the table, or one of the viewer's own.
Status Viewer::runSetCommand(const std::string& name, const std::string& value) {
  if (const SettingField* field = findSettingField(name)) return setSettingFromText(*field, mSettings, value);
  const bool on = value == "on";
  if (name == "exr") mExr = on;
  if (name == "play") mPlaying = on && mDuration > 0.0f;
  if (name == "panels") mShowPanels = on;
  if (name == "help") mShowHelp = on;
  if (name == "camera-mode") mRig.setMode(value == "fly" ? CameraMode::Fly : CameraMode::Orbit);
  if (name == "time") {
    const float t = std::stof(value);
    mTime = mDuration > 0.0f ? std::fmod(std::max(t, 0.0f), mDuration) : std::max(t, 0.0f);
  }
  if (name == "reference-view") {
    mReferenceView = value == "difference"     ? ReferenceView::Difference
                     : value == "side-by-side" ? ReferenceView::SideBySide
                                               : ReferenceView::Render;
  }
  return Ok{};
}

// What a user does with the mouse, the keys and the window: true in `handled` when `c` was one.
Status Viewer::runInputCommand(const ScriptCommand& c, WindowInput& input, bool& handled) {
  const auto& a = c.args;
  handled = true;
  if (c.verb == "orbit" || c.verb == "pan") {
    const glm::vec2 delta(std::stof(a[0]), std::stof(a[1]));
    if (c.verb == "orbit") {
      mRig.rotate(delta);
    } else {
      mRig.pan(delta);
    }
    return Ok{};
  }
  if (c.verb == "key" || c.verb == "hold") {
    // A press, held this frame (and `hold`'s further ones): the fly keys are read as held.
    const int key = keyFromName(a[0]);
    input.keys.push_back({key, 0, false});
    input.heldKeys.push_back(key);
    mScriptHeldKey = key;
    mScriptHeldFrames = c.verb == "hold" ? std::stoll(a[1]) - 1 : 0;
    return Ok{};
  }
  if (c.verb == "mouse" || c.verb == "click") {
    mScriptMouse = glm::vec2(std::stof(a[0]), std::stof(a[1]));
    if (c.verb == "click") {
      // Down this frame, up the next, when a widget acts on the release.
      input.buttons[0] = input.pressed[0] = true;
      mScriptWait = 1;
    }
    return Ok{};
  }
  if (c.verb == "select-node") {
    const int node = std::stoi(a[0]);
    if (node >= static_cast<int>(mStats.nodes.size()) || (node > 0 && !mFrameOk))
      return makeError("select-node " + a[0] + ": the last frame's tree has " +
                       std::to_string(mStats.nodes.size()) + " nodes");
    selectNode(node);
    return Ok{};
  }
  if (c.verb == "wheel") {
    input.wheel += std::stof(a[0]);
    return Ok{};
  }
  if (c.verb == "resize") {
    mScriptResize = glm::ivec2(std::stoi(a[0]), std::stoi(a[1]));
    mScriptResizeLine = c.line;
    mScriptResizeFrames = 0;
    mWindow->requestSize(*mScriptResize);
    return Ok{};
  }
  handled = false;
  return Ok{};
}

Status Viewer::runCommand(const ScriptCommand& c, WindowInput& input) {
  // parseScript checked verbs, argument counts and values.
  const auto& a = c.args;
  if (c.verb == "set") return runSetCommand(a[0], a[1]);
  bool handled = false;
  if (Status done = runInputCommand(c, input, handled); handled) return done;
  if (c.verb == "wait") {
    mScriptWait = std::stoll(a[0]);
    return Ok{};
  }
  if (c.verb == "wait-reference") {
    mScriptWaitReference = true;
    return Ok{};
  }
  if (c.verb == "camera") {
    const long long index = std::stoll(a[0]);
    if (index >= static_cast<long long>(mScene->cameras.size()))
      return makeError("camera " + a[0] + ": the scene has " + std::to_string(mScene->cameras.size()) + " camera(s)");
    selectCamera(static_cast<int>(index));
    return Ok{};
  }
  if (c.verb == "open") {
    openScene(a[0]);  // like a drop: a failure is a message and the old scene stays
    return Ok{};
  }
  if (c.verb == "reference") {
    mReferenceRequested = true;
    return Ok{};
  }
  if (c.verb == "bench") {
    requestBench(a.empty() ? "" : a[0], c.line);
    return Ok{};
  }
  if (c.verb == "wait-bench") {
    mScriptWaitBench = true;
    return Ok{};
  }
  if (c.verb == "screenshot") {
    mScreenshotRequests.push_back({a.empty() ? "" : a[0], c.line});
    return Ok{};
  }
  if (c.verb == "screenshot-window") {
    mWindowShot = {a[0], c.line};
    return Ok{};
  }
  if (c.verb == "quit") {
    mQuit = true;
    return Ok{};
  }
  return makeError("unknown command '" + c.verb + "'");
}

// ---------------------------------------------------------------------------------------------
// Keys and mouse

const std::vector<std::pair<std::string, std::string>>& viewerKeyHelp() {
  static const std::vector<std::pair<std::string, std::string>> kHelp = {
      {"F1", "help on/off"},
      {"F2", "panels on/off (the reference's stays)"},
      {"Tab", "next slider (arrows step it, digits type a value)"},
      {"left drag", "orbit (fly mode: look around)"},
      {"right/middle drag", "pan"},
      {"wheel", "dolly toward the target"},
      {"W A S D", "move forward, left, back, right (shift: faster)"},
      {"Q E", "move down, up"},
      {"F", "camera mode: orbit / fly"},
      {"C", "next glTF camera"},
      {"Space", "play / pause the animation"},
      {"[ ]", "scrub back / forward 0.1 s (shift: 1 s)"},
      {"0-9", "maximum reflection depth"},
      {"M", "next reflection method"},
      {"K", "culling on/off"},
      {"R", "ray-traced reference of this view"},
      {"B", "live bench: this view and its neighbours, error against time"},
      {"V", "show: render / side by side / difference"},
      {"P", "screenshot (PNG + JSON)"},
      {"X", "screenshots also in EXR"},
      {"Esc", "deselect the tree node, else quit"},
  };
  return kHelp;
}

void Viewer::handleKey(const KeyEvent& k) {
  const bool shift = (k.mods & GLFW_MOD_SHIFT) != 0;
  if (k.key == GLFW_KEY_LEFT_BRACKET || k.key == GLFW_KEY_RIGHT_BRACKET) {
    if (mDuration <= 0.0f) {
      if (!k.repeat) message("The scene has no animation");
      return;
    }
    const float step = (shift ? 1.0f : 0.1f) * (k.key == GLFW_KEY_LEFT_BRACKET ? -1.0f : 1.0f);
    mTime = std::fmod(std::fmod(mTime + step, mDuration) + mDuration, mDuration);
    return;
  }
  if (k.repeat) return;
  if (k.key >= GLFW_KEY_0 && k.key <= GLFW_KEY_9) {
    mSettings.maxDepth = k.key - GLFW_KEY_0;
    return;
  }
  switch (k.key) {
    case GLFW_KEY_F1: mShowHelp = !mShowHelp; break;
    case GLFW_KEY_F2: mShowPanels = !mShowPanels; break;
    case GLFW_KEY_ESCAPE:  // first leaves the selection, then the viewer
      if (!mSelectedPath.empty()) {
        selectNode(-1);
      } else {
        mQuit = true;
      }
      break;
    case GLFW_KEY_C: selectCamera(mCameraIndex + 1); break;
    case GLFW_KEY_SPACE:
      if (mDuration <= 0.0f) {
        message("The scene has no animation");
      } else {
        mPlaying = !mPlaying;
      }
      break;
    case GLFW_KEY_R: mReferenceRequested = true; break;
    case GLFW_KEY_B: requestBench("", 0); break;
    case GLFW_KEY_P: mScreenshotRequests.push_back({"", 0}); break;
    case GLFW_KEY_X:
      mExr = !mExr;
      message(mExr ? "Screenshots: PNG and EXR" : "Screenshots: PNG");
      break;
    case GLFW_KEY_M: {
      const SettingField& method = *findSettingField("method");
      method.setIndex(mSettings, (method.getIndex(mSettings) + 1) % static_cast<int>(method.choices.size()));
      message(std::string("Method: ") + toString(mSettings.method));
      break;
    }
    case GLFW_KEY_K: mSettings.culling = !mSettings.culling; break;
    case GLFW_KEY_F:
      mRig.setMode(mRig.mode() == CameraMode::Orbit ? CameraMode::Fly : CameraMode::Orbit);
      break;
    case GLFW_KEY_V:
      mReferenceView = mReferenceView == ReferenceView::Render       ? ReferenceView::SideBySide
                       : mReferenceView == ReferenceView::SideBySide ? ReferenceView::Difference
                                                                     : ReferenceView::Render;
      if (mReferenceView != ReferenceView::Render && !mReferenceResult)
        message("No reference yet: press R to trace one");
      break;
    default: break;
  }
}

void Viewer::handleMouse(const WindowInput& input, float /*seconds*/) {
  if (input.buttons[0]) mRig.rotate(input.mouseDelta);
  if (input.buttons[1] || input.buttons[2]) mRig.pan(input.mouseDelta);
  if (input.wheel != 0.0f) mRig.dolly(input.wheel);
}

// ---------------------------------------------------------------------------------------------
// Screenshots

SettingsFile Viewer::currentSettingsFile() const {
  SettingsFile file;
  file.settings = mSettings;
  // The method the shown frame was drawn with (auto's maps over the frame budget): the file
  // reproduces the image.
  if (mSettings.curved == CurvedMethod::Auto) file.settings.curved = mDrawnCurved;
  std::error_code ec;
  const fs::path scene = fs::absolute(mScene->sourcePath, ec);
  file.scene = ec ? mScene->sourcePath : scene.lexically_normal().string();
  file.time = mTime;
  file.view = mView;
  // The panels as they are, those not drawn yet as the settings file said.
  file.panelsCollapsed = mPanelsCollapsed;
  for (const char* title : kPanelTitles)
    if (auto need = mUi->panelNeed(title)) file.panelsCollapsed[title] = need->collapsed;
  return file;
}

void Viewer::takeScreenshot(const ShotRequest& request) {
  const Image image = mRenderer->readColor();
  const SettingsFile settings = currentSettingsFile();
  Result<ScreenshotFiles> saved = makeError("");
  if (request.path.empty()) {
    saved = saveScreenshot(uniqueScreenshotBase(mOutDir, std::chrono::system_clock::now()), image, settings,
                           true, mExr);
  } else {
    saved = saveScreenshotAs(outDirFile(mOutDir, request.path).string(), image, settings);
  }
  if (!saved) {
    if (request.scriptLine > 0) {
      scriptFailed(request.scriptLine, saved.error().message);
    } else {
      message("Screenshot failed: " + saved.error().message, true);
    }
    return;
  }
  std::string names;
  for (const std::string& f : saved->written) {
    std::printf("wrote       %s\n", f.c_str());
    names += (names.empty() ? "" : ", ") + fs::path(f).filename().string();
  }
  std::fflush(stdout);
  mMessages.push_back({"Saved " + names, false, std::chrono::steady_clock::now() + std::chrono::seconds(5), mFrameIndex});
}

void Viewer::takeWindowShot() {
  if (mWindowShot.path.empty()) return;
  const ShotRequest request = mWindowShot;
  mWindowShot = {};
  const Image image = mWindow->readBackBuffer();
  const fs::path path = outDirFile(mOutDir, request.path);
  if (Status written = writeImage(path.string(), image); !written) {
    if (request.scriptLine > 0) {
      scriptFailed(request.scriptLine, written.error().message);
    } else {
      message("Window screenshot failed: " + written.error().message, true);
    }
    return;
  }
  std::printf("wrote       %s\n", path.string().c_str());
  std::fflush(stdout);
}

// ---------------------------------------------------------------------------------------------
// Reference

void Viewer::startReference(int depth) {
  if (!mFrameOk) {
    message("No frame to compare with: the reference needs a rendered frame", true);
    return;
  }
  if (depth < 0) depth = mStats.maxDepth;
  mReference.start(*mScene, mView, depth, mRenderer->readColor());
  mReferenceResult.reset();
  message("Tracing the reference of this view (" + std::to_string(mStats.width) + "x" +
          std::to_string(mStats.height) + ", depth " + std::to_string(depth) + ")");
}

void Viewer::selectNode(int node) {
  mSelectedPath.clear();
  mSelectedNode = -1;
  if (node <= 0 || node >= static_cast<int>(mStats.nodes.size())) return;
  for (int n = node; n > 0; n = mStats.nodes[static_cast<std::size_t>(n)].parent)
    mSelectedPath.insert(mSelectedPath.begin(), mStats.nodes[static_cast<std::size_t>(n)].reflector);
  mSelectedNode = node;
}

void Viewer::pollReference() {
  auto outcome = mReference.takeOutcome();
  if (!outcome) return;
  if (!outcome->error.empty()) {
    message("Reference failed: " + outcome->error, true);
    return;
  }
  Status a = mRefRender.set(outcome->render, "reference: render");
  Status b = mRefImage.set(outcome->reference, "reference: ray traced");
  Status d = mRefDiff.set(outcome->difference, "reference: difference");
  if (!a || !b || !d) {
    message("Reference: cannot show the images: " + (!a ? a : !b ? b : d).error().message, true);
    return;
  }
  bindTexture(mRefRenderTex, mRefRender.texture().id());
  bindTexture(mRefImageTex, mRefImage.texture().id());
  bindTexture(mRefDiffTex, mRefDiff.texture().id());
  char text[160];
  const Comparison& c = outcome->comparison;
  std::snprintf(text, sizeof text, "Reference done in %.1f s: PSNR %.1f dB, reflective pixels %.1f dB",
                outcome->seconds, c.all.psnr, c.masked ? c.masked->psnr : 0.0);
  message(text);
  mReferenceResult = std::move(outcome);
  if (mReferenceView == ReferenceView::Render) mReferenceView = ReferenceView::SideBySide;
}

// ---------------------------------------------------------------------------------------------
// Presenting

ui::TextureId Viewer::bindTexture(ui::TextureId& slot, std::uint32_t glName) {
  if (!slot.valid()) {
    const bool frame = &slot == &mSceneTex || &slot == &mFallbackTex;
    slot = mUiRenderer->registerTexture2D(glName, frame ? kFrameImage : kLinearImage);
  } else {
    mUiRenderer->updateTexture(slot, glName);
  }
  return slot;
}

void Viewer::present() {
  const glm::ivec2 windowSize = mWindow->windowSize();
  const glm::ivec2 fbSize = mWindow->framebufferSize();
  mWindow->bindAndClear(glm::vec3(0.08f));
  if (fbSize.x <= 0 || fbSize.y <= 0) return;
  const float scale = windowSize.x > 0 ? static_cast<float>(fbSize.x) / static_cast<float>(windowSize.x) : 1.0f;
  const ui::Rect full{glm::vec2(0.0f), glm::vec2(windowSize)};
  const ui::Color white = ui::rgba(255, 255, 255);

  mBackground.clear();
  mBackground.setFont(&mUi->font());
  mBackground.displaySize = glm::vec2(windowSize);
  mBackground.framebufferScale = scale;
  mBackground.fontAtlas = &mUi->fontAtlas();
  // An explicit clip: the default "everything" rectangle overflows GlRenderer's integer scissor.
  mBackground.setClipRect(full);

  const bool showReference = mReferenceView != ReferenceView::Render && mReferenceResult;
  if (showReference && mReferenceView == ReferenceView::SideBySide) {
    const glm::vec2 size(static_cast<float>(mRefRender.texture().width()), static_cast<float>(mRefRender.texture().height()));
    const float half = 0.5f * full.width();
    const ui::Rect left = fitRect(size, ui::Rect{full.min, glm::vec2(half, full.max.y)});
    const ui::Rect right = fitRect(size, ui::Rect{glm::vec2(half, 0.0f), full.max});
    mBackground.addImage({mRefRenderTex, 0}, left, {0, 0}, {1, 1}, white);
    mBackground.addImage({mRefImageTex, 0}, right, {0, 0}, {1, 1}, white);
    mBackground.addText(left.min + glm::vec2(6.0f, 4.0f), white, "rasterized");
    mBackground.addText(right.min + glm::vec2(6.0f, 4.0f), white, "ray-traced reference");
  } else if (showReference) {
    const glm::vec2 size(static_cast<float>(mRefDiff.texture().width()), static_cast<float>(mRefDiff.texture().height()));
    const ui::Rect r = fitRect(size, full);
    mBackground.addImage({mRefDiffTex, 0}, r, {0, 0}, {1, 1}, white);
    mBackground.addText(r.min + glm::vec2(6.0f, 4.0f), white, "difference (black 0, yellow >= 0.1)");
  } else if (mFrameOk) {
    const TappedTexture& tapped = mTaps.sceneColor();
    if (tapped.name != 0) {
      // GL rows start at the bottom: flip v to show it upright.
      mBackground.addImage({bindTexture(mSceneTex, tapped.name), 0}, full, {0, 1}, {1, 0}, white);
    } else if (mFallbackScene.valid()) {
      mBackground.addImage({mFallbackTex, 0}, full, {0, 0}, {1, 1}, white);
    }
    // The hovered tree node's reflector: its reflection's screen rectangle.
    if (mHoveredNode > 0) {
      const PixelRect r = screenRectOf(mStats, mHoveredNode);
      if (!r.empty()) {
        const float h = static_cast<float>(mStats.height);
        const ui::Rect rect{glm::vec2(static_cast<float>(r.x0), h - static_cast<float>(r.y1)) / scale,
                            glm::vec2(static_cast<float>(r.x1), h - static_cast<float>(r.y0)) / scale};
        mBackground.addRectFilled(rect, ui::rgba(255, 210, 60, 60));
        mBackground.addRect(rect, ui::rgba(255, 210, 60, 255), 2.0f);
      }
    }
  }
  mUiRenderer->render(mBackground);
  mUiRenderer->render(mUi->endFrame());
}

// ---------------------------------------------------------------------------------------------
// Live bench

fs::path Viewer::benchCsvPath() const {
  return outDirFile(mOutDir, mBenchCsv);
}

void Viewer::requestBench(const std::string& csvPath, int scriptLine) {
  mBench.cancel();
  mBenchCsv = csvPath;
  mBenchScriptLine = scriptLine;
  // Refused before minutes of measuring, and again when writing (the file may appear meanwhile).
  if (!mBenchCsv.empty() && pathExists(benchCsvPath().string())) {
    benchFailed(benchCsvPath().string() + ": file exists; the bench does not overwrite");
    return;
  }
  mPlaying = false;  // every configuration is measured at the same moment of the animation
  const int depth = benchReferenceDepth();
  if (referenceMatchesView(mReferenceResult, depth)) {
    mBenchReferenceResult = mReferenceResult;
  } else if (!referenceMatchesView(mBenchReferenceResult, depth)) {
    if (!mFrameOk) {
      benchFailed("no frame to compare with: the bench needs a rendered frame");
      return;
    }
    mBenchReferenceResult.reset();
    mBenchReference.start(*mScene, mView, depth, mRenderer->readColor());
    mBenchPending = true;
    message("Bench: tracing its reference of this view first (depth " + std::to_string(depth) + ")");
    return;
  }
  startBench();
}

void Viewer::benchFailed(const std::string& what) {
  if (mBenchScriptLine > 0) {
    scriptFailed(mBenchScriptLine, what);
  } else {
    message("Bench: " + what, true);
  }
}

int Viewer::benchReferenceDepth() const {
  // One bounce deeper than the current depth: the neighbour with one more level is then
  // measured against light it can capture, and every configuration against a closer truth.
  return std::min(mStats.maxDepth + 1, kMaxReflectionDepth);
}

bool Viewer::referenceMatchesView(const std::optional<ReferenceOutcome>& outcome,
                                  int depth) const {
  if (!outcome || !outcome->error.empty() || !mFrameOk) return false;
  const ReferenceOutcome& r = *outcome;
  return r.reference.width() == mStats.width && r.reference.height() == mStats.height &&
         r.depth == depth && r.time == mScene->time && r.view == mView;
}

void Viewer::startBench() {
  mBenchPending = false;
  const std::optional<ReferenceOutcome>& ref = mBenchReferenceResult;
  Status started = ref ? mBench.start(*mScene, ref->view, mSettings, ref->reference, ref->mask)
                       : Status(makeError("bench: no reference"));
  if (!started) {
    benchFailed(started.error().message);
    return;
  }
  message("Bench: " + std::to_string(mBench.total()) + " configurations, one per frame");
}

glm::ivec2 Viewer::benchChartSize() const {
  const glm::ivec2 window = mWindow ? mWindow->windowSize() : glm::ivec2(1280, 720);
  // The middle column's width (the room between the side columns' panels), 4:3, and room
  // under it for the panel's lines and rows.
  const float padding = 2.0f * ui::Style{}.panelPadding.x + 4.0f;
  const int room = mMiddleRoom > 0.0f ? static_cast<int>(mMiddleRoom - padding) : window.x * 12 / 25;
  int width = std::clamp(room, 160, 720);
  width = std::min(width, std::max(160, (window.y - 200) * 4 / 3));
  return {width, width * 3 / 4};
}

void Viewer::redrawBenchChart() {
  const glm::ivec2 size = benchChartSize();
  mBenchChartSize = size;
  if (Result<Image> chart = mBench.chart(size.x, size.y); !chart) {
    // Said once per bench: the chart is redrawn after every configuration.
    if (mBench.done() == 1) message("Bench chart: " + chart.error().message, true);
  } else if (Status set = mBenchChart.set(*chart, "bench chart"); set) {
    bindTexture(mBenchChartTex, mBenchChart.texture().id());
  }
}

void Viewer::stepBench() {
  if (mBenchPending && !mBenchReference.running()) {
    // The reference came back or failed: its outcome is stored before running() turns false.
    mBenchReferenceResult = mBenchReference.takeOutcome();
    if (referenceMatchesView(mBenchReferenceResult, benchReferenceDepth())) {
      startBench();
    } else {
      mBenchPending = false;
      const std::string why = "bench: no reference of this view (it failed, or the view changed)";
      benchFailed(why);
    }
    return;
  }
  // A resized window resizes the panel's chart, also after the bench.
  if (!mBench.rows().empty() && benchChartSize() != mBenchChartSize) redrawBenchChart();
  if (!mBench.running() || !mBench.step(*mScene)) return;
  redrawBenchChart();
  if (mBench.running()) return;

  for (const std::string& e : mBench.errors()) message("Bench: " + e, true);
  message("Bench done: " + std::to_string(mBench.rows().size()) + " configurations");
  if (mBenchCsv.empty()) return;
  const fs::path path = benchCsvPath();
  Status written =
      pathExists(path.string())
          ? Status(makeError(path.string() + ": file exists; the bench does not overwrite"))
          : writeFileAtomically(path.string(), bench::formatCsv(mBench.rows()),
                                /*replace=*/false);
  if (!written) {
    benchFailed(written.error().message);
    return;
  }
  std::printf("wrote       %s\n", path.string().c_str());
  std::fflush(stdout);
}

}  // namespace specula::app
