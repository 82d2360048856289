// The OSMesa provider: libOSMesa alone (no libGL), a 3.3 core profile on a 1×1 client buffer.
#include <GL/osmesa.h>

#include <array>
#include <memory>

#include "render/context.h"

namespace ovoid::render {
namespace {

class OSMesaGlContext final : public GlContext {
 public:
  OSMesaGlContext() {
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
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr) throw RenderError("OSMesa refused a 3.3 core profile context");
    make_current();
  }
  ~OSMesaGlContext() override { OSMesaDestroyContext(context_); }
  OSMesaGlContext(const OSMesaGlContext&) = delete;
  OSMesaGlContext& operator=(const OSMesaGlContext&) = delete;

  void make_current() override {
    // GL_UNSIGNED_BYTE = 0x1401; the renderer draws into its own framebuffer object.
    if (!OSMesaMakeCurrent(context_, buffer_.data(), 0x1401, 1, 1)) {
      throw RenderError("OSMesaMakeCurrent failed");
    }
  }
  void* proc_address(const char* name) const override {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
  }
  ContextProvider provider() const override { return ContextProvider::OSMesa; }

 private:
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> buffer_{};
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
  return std::make_unique<OSMesaGlContext>();
}

}  // namespace ovoid::render
