// The EGL provider: Mesa's surfaceless platform, a 3.3 core profile context with no surface.
// GL entry points come from eglGetProcAddress, which resolves core functions as well
// (EGL_KHR_get_all_proc_addresses, checked below). The display is never terminated: EGL returns the
// same display to every context of the process, and terminating it would invalidate the others.
// libEGL is opened at run time (render/shared_library.h); <EGL/egl.h> gives the types only.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "render/context.h"
#include "render/shared_library.h"

namespace ovoid::render {
namespace {

// The EGL entry points ovoid calls, resolved from the library once per process.
struct EglApi {
  decltype(&eglGetError) get_error;
  decltype(&eglQueryString) query_string;
  decltype(&eglGetProcAddress) get_proc_address;
  decltype(&eglInitialize) initialize;
  decltype(&eglBindAPI) bind_api;
  decltype(&eglCreateContext) create_context;
  decltype(&eglDestroyContext) destroy_context;
  decltype(&eglMakeCurrent) make_current;
};

const EglApi& egl_api() {
  static const EglApi api = [] {
    const SharedLibrary& lib =
        SharedLibrary::open(library_of(ContextProvider::Egl),
                            "install an EGL loader and Mesa (Debian: libegl1 libgl1-mesa-dri)");
    return EglApi{lib.function<decltype(&eglGetError)>("eglGetError"),
                  lib.function<decltype(&eglQueryString)>("eglQueryString"),
                  lib.function<decltype(&eglGetProcAddress)>("eglGetProcAddress"),
                  lib.function<decltype(&eglInitialize)>("eglInitialize"),
                  lib.function<decltype(&eglBindAPI)>("eglBindAPI"),
                  lib.function<decltype(&eglCreateContext)>("eglCreateContext"),
                  lib.function<decltype(&eglDestroyContext)>("eglDestroyContext"),
                  lib.function<decltype(&eglMakeCurrent)>("eglMakeCurrent")};
  }();
  return api;
}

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
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(egl_api().get_error()));
  return std::string("EGL: ") + what + " failed (error " + code + ")";
}

class EglGlContext final : public GlContext {
 public:
  EglGlContext() : api_(egl_api()) {
    const char* client_extensions = api_.query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!has_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
      throw RenderError("EGL: the surfaceless platform (EGL_MESA_platform_surfaceless) is missing");
    }
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        api_.get_proc_address("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr)
      throw RenderError("EGL: eglGetPlatformDisplayEXT is missing");
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) throw RenderError(egl_error("eglGetPlatformDisplayEXT"));
    EGLint major = 0, minor = 0;
    if (!api_.initialize(display_, &major, &minor)) throw RenderError(egl_error("eglInitialize"));
    const char* extensions = api_.query_string(display_, EGL_EXTENSIONS);
    for (const char* needed : {"EGL_KHR_surfaceless_context", "EGL_KHR_get_all_proc_addresses",
                               "EGL_KHR_no_config_context"}) {
      if (!has_extension(extensions, needed)) {
        throw RenderError(std::string("EGL: the display lacks ") + needed);
      }
    }
    if (!api_.bind_api(EGL_OPENGL_API)) throw RenderError(egl_error("eglBindAPI(OpenGL)"));
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 3,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    context_ = api_.create_context(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) {
      throw RenderError(egl_error("eglCreateContext(3.3 core)"));
    }
    make_current();
  }
  ~EglGlContext() override {
    api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    api_.destroy_context(display_, context_);
  }
  EglGlContext(const EglGlContext&) = delete;
  EglGlContext& operator=(const EglGlContext&) = delete;

  void make_current() override {
    if (!api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw RenderError(egl_error("eglMakeCurrent"));
    }
  }
  void* proc_address(const char* name) const override {
    return reinterpret_cast<void*>(api_.get_proc_address(name));
  }
  ContextProvider provider() const override { return ContextProvider::Egl; }

 private:
  const EglApi& api_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context() {
  return std::make_unique<EglGlContext>();
}

}  // namespace ovoid::render
