// The viewer's GLFW window (see window.h). With view_gl.cpp, the only app/ code that calls GL
// directly: the window's own framebuffer is not a core/gl object.
#include "app/window.h"

#include <epoxy/gl.h>
// GLFW after epoxy, and without its own GL header: epoxy provides the GL declarations.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>

namespace specula::app {
namespace {

// glfwInit and window creation report through the error callback; keep the last message for
// the one-line error.
std::string gLastGlfwError;

void onGlfwError(int code, const char* description) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, " (GLFW error 0x%x)", static_cast<unsigned>(code));
  gLastGlfwError = std::string(description ? description : "unknown") + buffer;
}

Window* owner(GLFWwindow* window) { return static_cast<Window*>(glfwGetWindowUserPointer(window)); }

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  if (action == GLFW_RELEASE || key == GLFW_KEY_UNKNOWN) return;
  owner(window)->pending().keys.push_back({key, mods, action == GLFW_REPEAT});
}

void onChar(GLFWwindow* window, unsigned int codepoint) {
  owner(window)->pending().text.push_back(static_cast<char32_t>(codepoint));
}

void onMouseButton(GLFWwindow* window, int button, int action, int /*mods*/) {
  if (button < 0 || button > 2 || action != GLFW_PRESS) return;
  // GLFW: 0 left, 1 right, 2 middle, the order of ui::MouseButton.
  owner(window)->pending().pressed[button] = true;
}

void onScroll(GLFWwindow* window, double /*x*/, double y) {
  owner(window)->pending().wheel += static_cast<float>(y);
}

void onDrop(GLFWwindow* window, int count, const char** paths) {
  for (int i = 0; i < count; ++i) owner(window)->pending().drops.emplace_back(paths[i]);
}

// Keys the viewer reads as held (camera movement), polled each frame.
constexpr int kPolledKeys[] = {GLFW_KEY_W, GLFW_KEY_A, GLFW_KEY_S, GLFW_KEY_D, GLFW_KEY_Q, GLFW_KEY_E,
                               GLFW_KEY_UP, GLFW_KEY_DOWN, GLFW_KEY_LEFT, GLFW_KEY_RIGHT};

}  // namespace

Result<std::unique_ptr<Window>> Window::create(const WindowDesc& desc) {
  glfwSetErrorCallback(onGlfwError);
  gLastGlfwError.clear();
  if (glfwInit() != GLFW_TRUE) {
    return makeError("no display: cannot start GLFW: " + gLastGlfwError +
                     "; set DISPLAY, or run under xvfb-run for a virtual display");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, desc.debugContext ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);  // the scene renders into its own targets
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  GLFWwindow* handle = glfwCreateWindow(desc.width, desc.height, desc.title.c_str(), nullptr, nullptr);
  if (handle == nullptr) {
    const std::string why = gLastGlfwError;
    glfwTerminate();
    return makeError("cannot open an OpenGL 4.5 core window: " + why);
  }
  std::unique_ptr<Window> window(new Window());
  window->mWindow = handle;
  glfwSetWindowUserPointer(handle, window.get());
  glfwMakeContextCurrent(handle);
  glfwSwapInterval(desc.vsync ? 1 : 0);
  glfwSetKeyCallback(handle, onKey);
  glfwSetCharCallback(handle, onChar);
  glfwSetMouseButtonCallback(handle, onMouseButton);
  glfwSetScrollCallback(handle, onScroll);
  glfwSetDropCallback(handle, onDrop);
  return window;
}

Window::~Window() {
  if (mWindow != nullptr) glfwDestroyWindow(mWindow);
  glfwTerminate();
}

void Window::pollEvents() { glfwPollEvents(); }

WindowInput Window::takeInput() {
  WindowInput input = std::move(mPending);
  mPending = WindowInput{};
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(mWindow, &x, &y);
  const glm::ivec2 size = windowSize();
  const bool inside = glfwGetWindowAttrib(mWindow, GLFW_HOVERED) == GLFW_TRUE ||
                      (x >= 0 && y >= 0 && x < size.x && y < size.y);
  input.mouse = inside ? glm::vec2(static_cast<float>(x), static_cast<float>(y)) : glm::vec2(-1e30f);
  input.mouseDelta = (inside && mLastMouse.x > -1e29f) ? input.mouse - mLastMouse : glm::vec2(0.0f);
  mLastMouse = input.mouse;
  for (int b = 0; b < 3; ++b) input.buttons[b] = glfwGetMouseButton(mWindow, b) == GLFW_PRESS;
  for (int key : kPolledKeys)
    if (glfwGetKey(mWindow, key) == GLFW_PRESS) input.heldKeys.push_back(key);
  input.shift = glfwGetKey(mWindow, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                glfwGetKey(mWindow, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  input.ctrl = glfwGetKey(mWindow, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
               glfwGetKey(mWindow, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
  return input;
}

bool Window::shouldClose() const { return glfwWindowShouldClose(mWindow) == GLFW_TRUE; }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(mWindow, title.c_str()); }
void Window::swapBuffers() { glfwSwapBuffers(mWindow); }
void Window::requestSize(glm::ivec2 size) { glfwSetWindowSize(mWindow, size.x, size.y); }

glm::ivec2 Window::windowSize() const {
  int w = 0, h = 0;
  glfwGetWindowSize(mWindow, &w, &h);
  return {w, h};
}

glm::ivec2 Window::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(mWindow, &w, &h);
  return {w, h};
}

void Window::bindAndClear(const glm::vec3& displayColor) {
  const glm::ivec2 size = framebufferSize();
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glViewport(0, 0, size.x, size.y);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(displayColor.r, displayColor.g, displayColor.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

Image Window::readBackBuffer() const {
  const glm::ivec2 size = framebufferSize();
  if (size.x <= 0 || size.y <= 0) return Image();
  std::vector<std::uint8_t> bgra(static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y) * 4);
  GLint readFramebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  // The back buffer: under GLX (GLFW on Xvfb, llvmpipe) the front buffer reads back as zeros, and
  // GL_BGRA is the driver's native order (about 10x faster than GL_RGBA on llvmpipe).
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_BGRA, GL_UNSIGNED_BYTE, bgra.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFramebuffer));
  float decode[256];
  for (int i = 0; i < 256; ++i) decode[i] = srgbToLinear(static_cast<float>(i) / 255.0f);
  Image image(size.x, size.y);
  for (int y = 0; y < size.y; ++y) {
    const std::uint8_t* row = bgra.data() + static_cast<std::size_t>(size.y - 1 - y) * static_cast<std::size_t>(size.x) * 4;
    for (int x = 0; x < size.x; ++x) {
      const std::uint8_t* p = row + static_cast<std::size_t>(x) * 4;
      image.at(x, y) = glm::vec4(decode[p[2]], decode[p[1]], decode[p[0]], 1.0f);
    }
  }
  return image;
}

int keyFromName(const std::string& name) {
  static const std::map<std::string, int> kNames = {
      {"space", GLFW_KEY_SPACE},   {"escape", GLFW_KEY_ESCAPE}, {"esc", GLFW_KEY_ESCAPE},
      {"tab", GLFW_KEY_TAB},       {"enter", GLFW_KEY_ENTER},   {"[", GLFW_KEY_LEFT_BRACKET},
      {"]", GLFW_KEY_RIGHT_BRACKET}, {"left", GLFW_KEY_LEFT},   {"right", GLFW_KEY_RIGHT},
      {"up", GLFW_KEY_UP},         {"down", GLFW_KEY_DOWN},     {"backspace", GLFW_KEY_BACKSPACE},
  };
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (auto it = kNames.find(lower); it != kNames.end()) return it->second;
  if (lower.size() == 1 && lower[0] >= 'a' && lower[0] <= 'z') return GLFW_KEY_A + (lower[0] - 'a');
  if (lower.size() == 1 && lower[0] >= '0' && lower[0] <= '9') return GLFW_KEY_0 + (lower[0] - '0');
  if (lower.size() >= 2 && lower[0] == 'f') {
    const std::string digits = lower.substr(1);
    if (std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) {
      const int n = std::stoi(digits);
      if (n >= 1 && n <= 12) return GLFW_KEY_F1 + (n - 1);
    }
  }
  return -1;
}

}  // namespace specula::app
