// A provider library that cannot be loaded is a RenderError that names it and says what to
// install; a missing entry point names the library and the symbol.
#include "render/shared_library.h"

#include <catch2/catch.hpp>
#include <string>

#include "render/context.h"  // RenderError

using Catch::Matchers::Contains;

TEST_CASE("a missing provider library is a render error naming it", "[render]") {
  CHECK_THROWS_MATCHES(
      ovoid::render::SharedLibrary::open("libovoid-absent.so.1", "install the absent package"),
      ovoid::render::RenderError,
      Catch::Matchers::Predicate<ovoid::render::RenderError>([](const auto& e) {
        const std::string what = e.what();
        return what.find("libovoid-absent.so.1") != std::string::npos &&
               what.find("install the absent package") != std::string::npos;
      }));
  CHECK_FALSE(ovoid::render::SharedLibrary::available("libovoid-absent.so.1"));
}

TEST_CASE("a missing entry point is a render error naming library and symbol", "[render]") {
  const ovoid::render::SharedLibrary& libc = ovoid::render::SharedLibrary::open("libc.so.6", "");
  CHECK(libc.symbol("malloc") != nullptr);
  CHECK_THROWS_WITH(libc.symbol("ovoid_no_such_symbol"),
                    Contains("libc.so.6") && Contains("ovoid_no_such_symbol"));
}
