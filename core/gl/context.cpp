// Headless EGL context creation, adoption of a window's context, and the KHR_debug sink
// (see context.h). The only file that talks to EGL.
#include "core/gl/context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include "core/base/log.h"
#include "core/gl/out_of_memory.h"

namespace specula::gl {
namespace {

std::string eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: break;
  }
  return "EGL error " + std::to_string(error);
}

std::string eglFailure(const char* call) {
  return std::string(call) + " failed (" + eglErrorName(eglGetError()) + ")";
}

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t length = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length) {
    const bool startOk = p == list || p[-1] == ' ';
    const bool endOk = p[length] == '\0' || p[length] == ' ';
    if (startOk && endOk) return true;
  }
  return false;
}

// eglGetPlatformDisplayEXT returns the same EGLDisplay for the same platform and device, and
// one eglTerminate ends it for every context on it; so terminate only when the last Context
// using a display goes.
std::mutex gDisplayMutex;
std::map<EGLDisplay, int> gDisplayUsers;

bool acquireDisplay(EGLDisplay display, EGLint* major, EGLint* minor) {
  std::lock_guard<std::mutex> lock(gDisplayMutex);
  if (!eglInitialize(display, major, minor)) return false;
  ++gDisplayUsers[display];
  return true;
}

void releaseDisplay(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(gDisplayMutex);
  auto it = gDisplayUsers.find(display);
  if (it == gDisplayUsers.end()) return;
  if (--it->second == 0) {
    gDisplayUsers.erase(it);
    eglTerminate(display);
  }
}

// One way of getting an EGLDisplay, tried in the order createHeadless documents.
struct Candidate {
  std::string label;  // for messages: "EGL device 0 (hardware)", "surfaceless"
  EGLenum platform = 0;
  void* nativeDisplay = nullptr;
};

// The headless display and context once made current; or an error naming the step that failed.
struct Opened {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

Result<Opened> openContext(const Candidate& candidate, bool debug) {
  EGLDisplay display = eglGetPlatformDisplayEXT(candidate.platform, candidate.nativeDisplay, nullptr);
  if (display == EGL_NO_DISPLAY) return makeError(eglFailure("eglGetPlatformDisplayEXT"));
  EGLint major = 0;
  EGLint minor = 0;
  if (!acquireDisplay(display, &major, &minor)) return makeError(eglFailure("eglInitialize"));
  auto fail = [&](std::string message) -> Result<Opened> {
    releaseDisplay(display);
    return makeError(std::move(message));
  };
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_no_config_context") &&
      !hasExtension(extensions, "EGL_MESA_configless_context"))
    return fail("EGL_KHR_no_config_context missing");
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context"))
    return fail("EGL_KHR_surfaceless_context missing");
  if (!eglBindAPI(EGL_OPENGL_API)) return fail(eglFailure("eglBindAPI(EGL_OPENGL_API)"));

  // EGL 1.5 names the debug flag directly; EGL_KHR_create_context puts it in a flags word.
  const bool egl15 = major > 1 || (major == 1 && minor >= 5);
  std::vector<EGLint> attributes = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT};
  if (debug) {
    if (egl15) {
      attributes.insert(attributes.end(), {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE});
    } else {
      attributes.insert(attributes.end(), {EGL_CONTEXT_FLAGS_KHR, EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR});
    }
  }
  attributes.push_back(EGL_NONE);
  EGLContext context =
      eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes.data());
  if (context == EGL_NO_CONTEXT) return fail(eglFailure("eglCreateContext(OpenGL 4.5 core)"));
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    std::string message = eglFailure("eglMakeCurrent(EGL_NO_SURFACE)");
    eglDestroyContext(display, context);
    return fail(std::move(message));
  }
  return Opened{display, context};
}

void GLAPIENTRY debugCallback(GLenum source, GLenum type, GLuint id, GLenum severity,
                              GLsizei /*length*/, const GLchar* message, const void* user) {
  auto* context = static_cast<Context*>(const_cast<void*>(user));
  context->onDebugMessage(source, type, id, severity, message);
}

const char* debugSourceName(GLenum source) {
  switch (source) {
    case GL_DEBUG_SOURCE_API: return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM: return "window system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER: return "shader compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY: return "third party";
    case GL_DEBUG_SOURCE_APPLICATION: return "application";
    default: return "other";
  }
}

const char* debugTypeName(GLenum type) {
  switch (type) {
    case GL_DEBUG_TYPE_ERROR: return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY: return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    case GL_DEBUG_TYPE_MARKER: return "marker";
    default: return "other";
  }
}

std::string glString(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

Result<std::unique_ptr<Context>> Context::createHeadless(const ContextOptions& options) {
  const char* forced = std::getenv("SPECULA_EGL_PLATFORM");
  const std::string force = forced != nullptr ? forced : "";
  if (!force.empty() && force != "device" && force != "surfaceless")
    return makeError("SPECULA_EGL_PLATFORM=" + force + ": expected 'device' or 'surfaceless'");

  std::vector<std::string> tried;
  std::vector<Candidate> hardware;
  std::vector<Candidate> software;
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const bool platformBase = hasExtension(clientExtensions, "EGL_EXT_platform_base");

  if (force != "surfaceless") {
    if (!platformBase || !hasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
        !hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
      tried.push_back("EGL device platform: not supported by the EGL library");
    } else {
      EGLint count = 0;
      std::vector<EGLDeviceEXT> devices;
      if (eglQueryDevicesEXT(0, nullptr, &count) && count > 0) {
        devices.resize(static_cast<std::size_t>(count));
        if (!eglQueryDevicesEXT(count, devices.data(), &count)) count = 0;
        devices.resize(static_cast<std::size_t>(count));
      }
      if (devices.empty()) tried.push_back("EGL device platform: no devices");
      for (std::size_t i = 0; i < devices.size(); ++i) {
        const bool isSoftware =
            hasExtension(eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software");
        Candidate candidate{"EGL device " + std::to_string(i) +
                                (isSoftware ? " (software)" : " (hardware)"),
                            EGL_PLATFORM_DEVICE_EXT, devices[i]};
        (isSoftware ? software : hardware).push_back(std::move(candidate));
      }
    }
  }

  std::vector<Candidate> candidates = hardware;
  if (force != "device") {
    if (platformBase && hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
      candidates.push_back({"EGL surfaceless", EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY});
    } else {
      tried.push_back("surfaceless: EGL_MESA_platform_surfaceless not supported");
    }
  }
  candidates.insert(candidates.end(), software.begin(), software.end());

  for (const Candidate& candidate : candidates) {
    Result<Opened> opened = openContext(candidate, options.debug);
    if (!opened) {
      tried.push_back(candidate.label + ": " + opened.error().message);
      continue;
    }
    std::unique_ptr<Context> context(new Context());
    context->mEglDisplay = opened->display;
    context->mEglContext = opened->context;
    context->mPlatform = candidate.label;
    Status status = context->initialise(options);
    if (!status) {
      tried.push_back(candidate.label + ": " + status.error().message);
      continue;  // ~Context releases the EGL objects
    }
    logDebug("OpenGL context: " + context->mPlatform + ", " + context->renderer() + ", " +
             context->version());
    return context;
  }

  std::string message = "no OpenGL 4.5 context:";
  for (std::size_t i = 0; i < tried.size(); ++i) message += (i == 0 ? " " : "; ") + tried[i];
  if (tried.empty()) message += " no EGL platform to try";
  return makeError(message);
}

Result<std::unique_ptr<Context>> Context::adoptCurrent(const ContextOptions& options) {
  std::unique_ptr<Context> context(new Context());
  context->mPlatform = "adopted";
  Status status = context->initialise(options);
  if (!status) return makeError("cannot adopt the current OpenGL context: " + status.error().message);
  return context;
}

Status Context::initialise(const ContextOptions& options) {
  if (glGetString(GL_VERSION) == nullptr) return makeError("no OpenGL context is current");
  mVersion = epoxy_gl_version();
  if (mVersion < 45) {
    return makeError("OpenGL 4.5 core is required, got " + version() + " (" + renderer() + ")");
  }
  mDebug = options.debug;
  if (mDebug) {
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous: the message arrives inside the offending call, so a debugger breakpoint in
    // the callback shows the culprit and tests can count errors right after a call.
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &mPreviousCallback);
    glGetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &mPreviousUserParam);
    glDebugMessageCallback(debugCallback, this);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  }
  return Ok{};
}

Context::~Context() {
  if (mDebug && (mEglContext == nullptr || eglGetCurrentContext() == mEglContext)) {
    GLDEBUGPROC previous = nullptr;
    static_assert(sizeof previous == sizeof mPreviousCallback);
    std::memcpy(&previous, &mPreviousCallback, sizeof previous);  // object -> function pointer
    glDebugMessageCallback(previous, mPreviousUserParam);
  }
  if (mEglDisplay != nullptr) {
    auto* display = static_cast<EGLDisplay>(mEglDisplay);
    if (eglGetCurrentContext() == mEglContext) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    if (mEglContext != nullptr) eglDestroyContext(display, static_cast<EGLContext>(mEglContext));
    releaseDisplay(display);
  }
}

Status Context::makeCurrent() {
  if (mEglDisplay == nullptr) return Ok{};
  if (!eglMakeCurrent(static_cast<EGLDisplay>(mEglDisplay), EGL_NO_SURFACE, EGL_NO_SURFACE,
                      static_cast<EGLContext>(mEglContext)))
    return makeError(eglFailure("eglMakeCurrent"));
  return Ok{};
}

std::string Context::renderer() const { return glString(GL_RENDERER); }
std::string Context::version() const { return glString(GL_VERSION); }

void Context::onDebugMessage(unsigned source, unsigned type, unsigned id, unsigned severity,
                             const char* message) {
  std::string text = message != nullptr ? message : "";
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const std::string line = std::string("GL ") + debugTypeName(type) + " (" +
                           debugSourceName(source) + ", id " + std::to_string(id) + "): " + text;
  if (type == GL_DEBUG_TYPE_ERROR && source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
    // Compile failures already come back as a Result with the full log (program.h); they are
    // expected errors, not misuse of the API, so they are not counted.
    logDebug(line);
  } else if (type == GL_DEBUG_TYPE_ERROR) {
    mErrorCount.fetch_add(1);
    if (!holdDebugError(line)) logError(line);
  } else if (type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR || type == GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR ||
             severity == GL_DEBUG_SEVERITY_HIGH) {
    logWarning(line);
  } else {
    logDebug(line);
  }
}

}  // namespace specula::gl
