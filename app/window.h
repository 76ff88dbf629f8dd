// Window: the viewer's GLFW window with an OpenGL 4.5 core context, and the input it gathered
// between two frames (for the overlay and for the viewer's own keys). GLFW lives only in app/;
// the rest of Specula adopts the context through gl::Context::adoptCurrent().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/base/result.h"
#include "core/image/image.h"

struct GLFWwindow;

namespace specula::app {

struct WindowDesc {
  int width = 1280;  // client area, logical pixels
  int height = 720;
  std::string title = "Specula";
  bool vsync = true;
  bool debugContext = true;  // KHR_debug messages reach core/base/log.h
};

// A key event: GLFW key code (GLFW_KEY_*) and modifier bits (GLFW_MOD_*), press or repeat.
struct KeyEvent {
  int key = 0;
  int mods = 0;
  bool repeat = false;
};

// What happened since the previous takeInput(). Mouse positions are logical pixels from the
// window's top-left, y down.
struct WindowInput {
  glm::vec2 mouse{-1e30f};     // now; far negative when outside the window
  glm::vec2 mouseDelta{0.0f};  // movement since the last frame (0 when it entered or left)
  bool buttons[3] = {false, false, false};   // held: left, right, middle
  bool pressed[3] = {false, false, false};   // went down during the frame
  float wheel = 0.0f;          // notches, positive away from the user
  std::vector<KeyEvent> keys;  // presses and repeats, in order
  std::vector<int> heldKeys;   // GLFW keys held now, among those the viewer polls (fly keys)
  bool shift = false;
  bool ctrl = false;
  std::u32string text;         // typed characters
  std::vector<std::string> drops;  // files dropped onto the window
};

class Window {
 public:
  // Fails with one line when there is no display ("no display: ...") or no OpenGL 4.5 core
  // context. The context is current on the calling thread when this returns.
  static Result<std::unique_ptr<Window>> create(const WindowDesc& desc);
  ~Window();  // destroys the window and terminates GLFW
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  void pollEvents();
  WindowInput takeInput();  // everything gathered since the last call
  bool shouldClose() const;
  void setTitle(const std::string& title);
  // Asks for a client area of `size` logical pixels. The window system may apply it later or
  // not at all: windowSize() says what it is.
  void requestSize(glm::ivec2 size);
  void swapBuffers();

  glm::ivec2 windowSize() const;       // logical pixels
  glm::ivec2 framebufferSize() const;  // pixels
  // Binds the window's framebuffer for drawing with a full viewport and clears it.
  void bindAndClear(const glm::vec3& displayColor);
  // The back buffer as shown (display-encoded values decoded to linear, so writeImage gives the
  // same bytes back), row 0 at the top. Call after drawing and before swapBuffers().
  Image readBackBuffer() const;

  // Internal: GLFW callbacks.
  WindowInput& pending() { return mPending; }

 private:
  Window() = default;
  GLFWwindow* mWindow = nullptr;
  WindowInput mPending;
  glm::vec2 mLastMouse{-1e30f};
};

// The GLFW key code for a name as the viewer script writes it ("P", "F1", "Space", "Escape",
// "[", "1"), or -1.
int keyFromName(const std::string& name);

}  // namespace specula::app
