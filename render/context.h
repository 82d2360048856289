// ovoid::render::GlContext — an off-screen OpenGL 3.3 core context behind one small interface.
//
// Two providers, both built when their libraries are found and chosen at run time:
// - OSMesa (libOSMesa, Mesa's off-screen interface; removed from Mesa 25.1): a 3.3 core profile
//   context made current on a 1×1 client buffer; the renderer draws into its own framebuffer
//   object, so the buffer's size does not matter.
// - EGL surfaceless (EGL_MESA_platform_surfaceless, EGL_KHR_surfaceless_context): a 3.3 core
//   context made current with no surface at all.
// The renderer calls GL only through function pointers resolved by proc_address() of the context
// it owns (render/gl_functions.h), so neither libGL nor a global loader is linked and both
// providers can live in one process. The provider libraries themselves are not linked either:
// each is dlopen'ed when its first context is created (render/shared_library.h), so a program
// that draws nothing never loads Mesa. A provider is "built" when its headers were found at
// configure time and "available" when its library also loads on this machine.
//
// Choice: an explicit provider, else $OVOID_GL_CONTEXT ("osmesa" or "egl"), else the first built
// provider that is available (OSMesa, then EGL), else the first built one (whose creation then
// fails with the loader's message).
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ovoid::render {

/// No usable GL context (library absent, context creation refused, GL error). Not an input error.
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

enum class ContextProvider { OSMesa, Egl };

const char* to_string(ContextProvider provider);  ///< "osmesa", "egl"
std::optional<ContextProvider> parse_context_provider(const std::string& name);
/// The providers compiled into this build, OSMesa first.
std::vector<ContextProvider> built_providers();
/// The library a provider loads at run time: "libOSMesa.so.8", "libEGL.so.1" (CMake cache
/// variables OVOID_OSMESA_LIBRARY, OVOID_EGL_LIBRARY).
const char* library_of(ContextProvider provider);
/// Whether the provider is built and its library loads (loading it, once per process).
bool provider_available(ContextProvider provider);
/// The built providers whose library loads on this machine, OSMesa first.
std::vector<ContextProvider> available_providers();
/// $OVOID_GL_CONTEXT when set (throws InputError naming the variable for an unknown or unbuilt
/// provider), else the first available provider, else the first built one.
ContextProvider default_provider();

class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes this context current on the calling thread; throws RenderError on failure.
  virtual void make_current() = 0;
  /// The address of a GL entry point (core or extension) for this context, or null.
  virtual void* proc_address(const char* name) const = 0;
  virtual ContextProvider provider() const = 0;
};

/// Creates (and makes current) a 3.3 core profile context; throws RenderError when the provider is
/// not built, its library cannot be loaded (naming the library and what to install) or it refuses.
std::unique_ptr<GlContext> create_context(ContextProvider provider);

}  // namespace ovoid::render
