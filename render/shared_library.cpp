#include "render/shared_library.h"

#include <dlfcn.h>

#include <map>
#include <memory>
#include <mutex>

#include "render/context.h"

namespace ovoid::render {
namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

// Opened libraries by name, never closed (see the header). An empty slot: the last dlopen of that
// name failed (the next open() tries again).
std::map<std::string, std::unique_ptr<SharedLibrary>>& registry() {
  static std::map<std::string, std::unique_ptr<SharedLibrary>> libraries;
  return libraries;
}

}  // namespace

const SharedLibrary& SharedLibrary::open(const std::string& name, const std::string& hint) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  std::unique_ptr<SharedLibrary>& slot = registry()[name];
  if (!slot) {
    // RTLD_LOCAL: the provider's symbols are reached through symbol() only, never by name.
    void* handle = ::dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      throw RenderError("cannot load " + name + " (" + (why != nullptr ? why : "unknown reason") +
                        "); " + hint);
    }
    slot.reset(new SharedLibrary(name, handle));
  }
  return *slot;
}

bool SharedLibrary::available(const std::string& name) {
  try {
    open(name, "");
    return true;
  } catch (const RenderError&) {
    return false;
  }
}

void* SharedLibrary::symbol(const char* symbol_name) const {
  ::dlerror();
  void* address = ::dlsym(handle_, symbol_name);
  if (address == nullptr) {
    throw RenderError(name_ + " lacks the entry point " + symbol_name);
  }
  return address;
}

}  // namespace ovoid::render
