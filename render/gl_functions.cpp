#include "render/gl_functions.h"

#include <string>

namespace ovoid::render {

GlFunctions load_gl_functions(const GlContext& context) {
  GlFunctions gl;
#define OVOID_GL_LOAD(type, name)                                                  \
  gl.name = reinterpret_cast<type>(context.proc_address("gl" #name));              \
  if (gl.name == nullptr) {                                                        \
    throw RenderError(std::string("OpenGL entry point gl" #name " is missing (") + \
                      to_string(context.provider()) + ")");                        \
  }
  OVOID_GL_FUNCTIONS(OVOID_GL_LOAD)
#undef OVOID_GL_LOAD
  return gl;
}

}  // namespace ovoid::render
