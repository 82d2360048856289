#include "render/context.h"

#include <cstdlib>

#include "core/error.h"
#include "render/shared_library.h"

namespace ovoid::render {

#ifdef OVOID_RENDER_HAVE_OSMESA
std::unique_ptr<GlContext> create_osmesa_context();  // context_osmesa.cpp
#endif
#ifdef OVOID_RENDER_HAVE_EGL
std::unique_ptr<GlContext> create_egl_context();  // context_egl.cpp
#endif

const char* to_string(ContextProvider provider) {
  switch (provider) {
    case ContextProvider::OSMesa:
      return "osmesa";
    case ContextProvider::Egl:
      return "egl";
  }
  return "?";
}

std::optional<ContextProvider> parse_context_provider(const std::string& name) {
  if (name == "osmesa") return ContextProvider::OSMesa;
  if (name == "egl") return ContextProvider::Egl;
  return std::nullopt;
}

std::vector<ContextProvider> built_providers() {
  std::vector<ContextProvider> built;
#ifdef OVOID_RENDER_HAVE_OSMESA
  built.push_back(ContextProvider::OSMesa);
#endif
#ifdef OVOID_RENDER_HAVE_EGL
  built.push_back(ContextProvider::Egl);
#endif
  return built;
}

const char* library_of(ContextProvider provider) {
  switch (provider) {
    case ContextProvider::OSMesa:
      return OVOID_OSMESA_LIBRARY;
    case ContextProvider::Egl:
      return OVOID_EGL_LIBRARY;
  }
  return "?";
}

bool provider_available(ContextProvider provider) {
  bool is_built = false;
  for (ContextProvider b : built_providers()) is_built = is_built || b == provider;
  return is_built && SharedLibrary::available(library_of(provider));
}

std::vector<ContextProvider> available_providers() {
  std::vector<ContextProvider> available;
  for (ContextProvider b : built_providers()) {
    if (provider_available(b)) available.push_back(b);
  }
  return available;
}

ContextProvider default_provider() {
  const std::vector<ContextProvider> built = built_providers();
  if (const char* env = std::getenv("OVOID_GL_CONTEXT"); env != nullptr && *env != '\0') {
    const std::optional<ContextProvider> p = parse_context_provider(env);
    bool is_built = false;
    for (ContextProvider b : built) is_built = is_built || (p && *p == b);
    if (!is_built) {
      throw InputError(std::string("environment variable 'OVOID_GL_CONTEXT': '") + env +
                       "' is not a context provider of this build (osmesa or egl)");
    }
    return *p;
  }
  if (built.empty()) throw RenderError("no OpenGL context provider was built (need OSMesa or EGL)");
  for (ContextProvider b : built) {
    if (provider_available(b)) return b;
  }
  return built.front();
}

std::unique_ptr<GlContext> create_context(ContextProvider provider) {
  switch (provider) {
    case ContextProvider::OSMesa:
#ifdef OVOID_RENDER_HAVE_OSMESA
      return create_osmesa_context();
#else
      break;
#endif
    case ContextProvider::Egl:
#ifdef OVOID_RENDER_HAVE_EGL
      return create_egl_context();
#else
      break;
#endif
  }
  throw RenderError(std::string("context provider '") + to_string(provider) + "' is not built");
}

}  // namespace ovoid::render
