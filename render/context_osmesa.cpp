// The OSMesa provider: libOSMesa alone (no libGL), a 3.3 core profile on a 1×1 client buffer.
// libOSMesa is opened at run time (render/shared_library.h); <GL/osmesa.h> gives the types only.
#include <GL/osmesa.h>

#include <array>
#include <memory>

#include "render/context.h"
#include "render/shared_library.h"

namespace ovoid::render {
namespace {

// The four OSMesa entry points ovoid calls, resolved from the library once per process.
struct OSMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs;
  decltype(&OSMesaDestroyContext) destroy_context;
  decltype(&OSMesaMakeCurrent) make_current;
  decltype(&OSMesaGetProcAddress) get_proc_address;
};

const OSMesaApi& osmesa_api() {
  static const OSMesaApi api = [] {
    const SharedLibrary& lib = SharedLibrary::open(library_of(ContextProvider::OSMesa),
                                                   "install Mesa's OSMesa (Debian: libosmesa6)");
    return OSMesaApi{
        lib.function<decltype(&OSMesaCreateContextAttribs)>("OSMesaCreateContextAttribs"),
        lib.function<decltype(&OSMesaDestroyContext)>("OSMesaDestroyContext"),
        lib.function<decltype(&OSMesaMakeCurrent)>("OSMesaMakeCurrent"),
        lib.function<decltype(&OSMesaGetProcAddress)>("OSMesaGetProcAddress")};
  }();
  return api;
}

class OSMesaGlContext final : public GlContext {
 public:
  OSMesaGlContext() : api_(osmesa_api()) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = api_.create_context_attribs(attributes, nullptr);
    if (context_ == nullptr) throw RenderError("OSMesa refused a 3.3 core profile context");
    make_current();
  }
  ~OSMesaGlContext() override { api_.destroy_context(context_); }
  OSMesaGlContext(const OSMesaGlContext&) = delete;
  OSMesaGlContext& operator=(const OSMesaGlContext&) = delete;

  void make_current() override {
    // GL_UNSIGNED_BYTE = 0x1401; the renderer draws into its own framebuffer object.
    if (!api_.make_current(context_, buffer_.data(), 0x1401, 1, 1)) {
      throw RenderError("OSMesaMakeCurrent failed");
    }
  }
  void* proc_address(const char* name) const override {
    return reinterpret_cast<void*>(api_.get_proc_address(name));
  }
  ContextProvider provider() const override { return ContextProvider::OSMesa; }

 private:
  const OSMesaApi& api_;
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> buffer_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
  return std::make_unique<OSMesaGlContext>();
}

}  // namespace ovoid::render
