#include "core/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>

namespace ovoid {

NumberText read_number(std::string_view text) {
  if (text.empty()) return {0, NumberError::Empty};
  // Fast path: std::from_chars (libstdc++ 12: Lemire's fast_float algorithm) rounds correctly, as
  // strtod does, so where it reads the whole text as a finite double that double is strtod's.
  // Its syntax is a subset of strtod's decimal one (no leading space, '+' or hexadecimal), and
  // it reports underflow as an error; everything it does not take goes to strtod below, which
  // decides (and words) the rest exactly as before. About 10x faster than strtod on 17 digits.
  double fast = 0;
  const std::from_chars_result r = std::from_chars(text.data(), text.data() + text.size(), fast);
  if (r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(fast))
    return {fast, NumberError::None};
  const std::string copy(text);  // strtod needs a terminated string
  char* end = nullptr;
  const double value = std::strtod(copy.c_str(), &end);
  if (end == copy.c_str() || end != copy.c_str() + copy.size()) return {0, NumberError::NotANumber};
  if (std::isfinite(value)) return {value, NumberError::None};  // underflow included, see header
  // strtod returns ±HUGE_VAL (infinity) both for "inf" as written and on overflow.
  const std::string_view digits = text.substr(text.find_first_not_of(" \t\n\v\f\r+-"));
  const bool written_infinite =
      std::isnan(value) || (!digits.empty() && (digits[0] == 'i' || digits[0] == 'I'));
  return {0, written_infinite ? NumberError::NotFinite : NumberError::OutOfRange};
}

const char* to_string(NumberError error) {
  switch (error) {
    case NumberError::None:
      return "";
    case NumberError::Empty:
      return "empty (expected a number)";
    case NumberError::NotANumber:
      return "not a number";
    case NumberError::NotFinite:
      return "must be finite";
    case NumberError::OutOfRange:
      return "out of range, beyond the largest double 1.7976931348623157e308";
  }
  return "";
}

}  // namespace ovoid
