// ovoid::render::SharedLibrary — a GL provider library (libOSMesa, libEGL) opened at run time.
//
// The `ovoid` binary links no GL library: the providers are dlopen'ed the first time something is
// drawn, so the commands that draw nothing (`ovoid check` and the others) do not pay for loading
// Mesa and LLVM at start-up (about 100 ms of CPU per start with Debian 12's Mesa 22.3). A library
// stays loaded until the process exits: Mesa's drivers keep process-wide state (LLVM, the EGL
// display) that unloading would pull from under live contexts.
#pragma once

#include <string>
#include <utility>

namespace ovoid::render {

class SharedLibrary {
 public:
  /// dlopen(name) once per process (later calls return the same library); throws RenderError
  /// naming the library, the loader's reason and `hint` (what to install) when it cannot be loaded.
  static const SharedLibrary& open(const std::string& name, const std::string& hint);
  /// Whether dlopen(name) succeeds (the library is then kept, as open() keeps it).
  static bool available(const std::string& name);

  /// The address of `symbol`; throws RenderError naming the library and the symbol when absent.
  void* symbol(const char* symbol) const;
  const std::string& name() const { return name_; }

  /// The symbol as a function pointer of type F (e.g. decltype(&OSMesaMakeCurrent)).
  template <typename F>
  F function(const char* symbol_name) const {
    return reinterpret_cast<F>(symbol(symbol_name));
  }

 private:
  SharedLibrary(std::string name, void* handle) : name_(std::move(name)), handle_(handle) {}
  std::string name_;
  void* handle_;
};

}  // namespace ovoid::render
