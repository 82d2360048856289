// read_number: the double nearest to the text for every finite double, subnormals included.
#include "core/number_text.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

using ovoid::NumberError;
using ovoid::read_number;

TEST_CASE("read_number reads subnormals and underflow as the nearest double", "[number]") {
  // strtod sets ERANGE for these; each is nevertheless the correctly rounded double (issue 11).
  const double tiny = std::numeric_limits<double>::denorm_min();  // 2^-1074
  const struct {
    const char* text;
    double value;
  } cases[] = {
      {"5e-324", tiny},
      {"-5e-324", -tiny},
      {"0x1p-1074", tiny},
      {"4.9406564584124654e-324", tiny},
      {"2.2250738585072009e-308", 0x0.fffffffffffffp-1022},  // the largest subnormal
      {"1e-310", 1e-310},
      {"1e-400", 0.0},  // below half of 2^-1074: the nearest double is 0
      {"1.7976931348623157e308", std::numeric_limits<double>::max()},
      {"0.1", 0.1},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    const ovoid::NumberText n = read_number(c.text);
    CHECK(n.error == NumberError::None);
    CHECK(n.value == c.value);
  }
}

TEST_CASE("read_number rejects what has no finite nearest double", "[number]") {
  const struct {
    const char* text;
    NumberError error;
  } cases[] = {
      {"", NumberError::Empty},
      {"1x", NumberError::NotANumber},
      {" ", NumberError::NotANumber},
      {"zero", NumberError::NotANumber},
      {"1e400", NumberError::OutOfRange},
      {"-1e400", NumberError::OutOfRange},
      {"0x1p1024", NumberError::OutOfRange},
      {"inf", NumberError::NotFinite},
      {"-Infinity", NumberError::NotFinite},
      {"nan", NumberError::NotFinite},
  };
  for (const auto& c : cases) {
    CAPTURE(c.text);
    CHECK(read_number(c.text).error == c.error);
    CHECK(std::string(ovoid::to_string(c.error)).size() > 0);
  }
}

TEST_CASE("read_number gives strtod's double for every text strtod reads whole", "[number]") {
  // read_number takes std::from_chars's answer where it reads the whole text and strtod's
  // elsewhere; both round correctly, so on any text the two must agree bit for bit. Random
  // doubles over the whole exponent range (subnormals included) printed in several formats.
  const std::uint32_t seed = 15002;
  std::mt19937_64 rng(seed);
  CAPTURE(seed);
  const char* formats[] = {"%.17g", "%.16g", "%.6g", "%.3e", "%a", "%.20f", "%+.17g", " %.9g"};
  int read = 0, strtod_differs = 0;
  for (int i = 0; i < 20000; ++i) {
    std::uint64_t bits = rng();
    if (i % 10 == 0) bits &= 0x800fffffffffffffull;  // subnormal
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    for (const char* format : formats) {
      char text[512];
      std::snprintf(text, sizeof text, format, x);
      char* end = nullptr;
      const double expected = std::strtod(text, &end);
      if (*end != '\0' || !std::isfinite(expected)) continue;
      const ovoid::NumberText n = read_number(text);
      ++read;
      strtod_differs += n.error != NumberError::None || std::memcmp(&n.value, &expected, 8) != 0;
    }
  }
  CHECK(read > 100000);
  CHECK(strtod_differs == 0);
}
