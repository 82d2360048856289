// The EGL provider: Mesa's surfaceless platform, a 3.3 core profile context with no surface.
// GL entry points come from eglGetProcAddress, which resolves core functions as well
// (EGL_KHR_get_all_proc_addresses, checked below). The display is never terminated: EGL returns the
// same display to every context of the process, and terminating it would invalidate the others.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "render/context.h"

namespace ovoid::render {
namespace {

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + 1, name)) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

std::string egl_error(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string("EGL: ") + what + " failed (error " + code + ")";
}

class EglGlContext final : public GlContext {
 public:
  EglGlContext() {
    const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
      throw RenderError("EGL: the surfaceless platform (EGL_MESA_platform_surfaceless) is missing");
    }
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr)
      throw RenderError("EGL: eglGetPlatformDisplayEXT is missing");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) throw RenderError(egl_error("eglGetPlatformDisplayEXT"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) throw RenderError(egl_error("eglInitialize"));
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    for (const char* needed : {"EGL_KHR_surfaceless_context", "EGL_KHR_get_all_proc_addresses",
                               "EGL_KHR_no_config_context"}) {
      if (!has_extension(extensions, needed)) {
        throw RenderError(std::string("EGL: the display lacks ") + needed);
      }
    }
    if (!eglBindAPI(EGL_OPENGL_API)) throw RenderError(egl_error("eglBindAPI(OpenGL)"));
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 3,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) {
      throw RenderError(egl_error("eglCreateContext(3.3 core)"));
    }
    make_current();
  }
  ~EglGlContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  EglGlContext(const EglGlContext&) = delete;
  EglGlContext& operator=(const EglGlContext&) = delete;

  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw RenderError(egl_error("eglMakeCurrent"));
    }
  }
  void* proc_address(const char* name) const override {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
  }
  ContextProvider provider() const override { return ContextProvider::Egl; }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context() {
  return std::make_unique<EglGlContext>();
}

}  // namespace ovoid::render
