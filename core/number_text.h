// A number read from text, the one way every reader of ovoid's inputs reads one (the pair CSV, the
// command-line options; the scene and clip readers can call it too).
//
// Every finite double is a valid number, subnormals included. The text is read by std::from_chars
// where it takes the whole text (plain decimal: the common case, about 10x faster), else by strtod
// (decimal or hexadecimal); both round correctly, so the value is the same either way, and the
// result is the double nearest to the text — as "0.1" reads as the double nearest to 0.1, "5e-324"
// reads as the smallest subnormal 2^-1074 and "1e-400" as 0. strtod's ERANGE on underflow is
// therefore not an error (it was: issue 11, defect 1). Rejected are an empty text, trailing
// characters, NaN and infinity, and a magnitude beyond the largest double (about 1.8e308), which
// has no nearest finite double.
#pragma once

#include <string_view>

namespace ovoid {

enum class NumberError {
  None,
  Empty,       ///< nothing to read
  NotANumber,  ///< not the syntax of a number, or characters after it
  NotFinite,   ///< NaN or infinity as written
  OutOfRange,  ///< beyond the largest finite double
};

struct NumberText {
  double value = 0;  ///< the double nearest to the text when error is None, else 0
  NumberError error = NumberError::None;
};

/// The whole of `text` as a double (strtod's syntax, leading white space skipped as strtod does).
NumberText read_number(std::string_view text);

/// What is wrong, worded for an error message: "empty (expected a number)", "not a number", "must
/// be finite", "out of range, beyond the largest double 1.7976931348623157e308"; "" for None.
const char* to_string(NumberError error);

}  // namespace ovoid
