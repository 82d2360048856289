// ovoid::InputError — the one exception type for invalid input — and the one wording of its
// message.
//
// Thrown at a boundary (the Ellipsoid constructor, a file reader, an option parser) when what came
// in cannot be used. what() names the file, line and field wherever they are known, in the form
// "FILE:LINE: field 'NAME': what is wrong (got VALUE)", built by input_message so that every reader
// words it the same way. Internal invariants use assert instead.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace ovoid {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// "FILE:LINE: field 'FIELD': WHAT (got GOT)", each part left out where it is not known: line 0,
/// an empty field, an empty got (so "FILE: WHAT" for a problem of the whole file). `got` is shown
/// as given: pass quote_input(text) for text taken from the input, a number as it was printed.
std::string input_message(std::string_view file, int line, std::string_view field,
                          std::string_view what, std::string_view got = {});

/// The InputError of input_message(file, line, field, what, got), to throw.
InputError input_error(std::string_view file, int line, std::string_view field,
                       std::string_view what, std::string_view got = {});

/// Text taken from the input as a message shows it: in single quotes, control characters as '?',
/// at most 40 characters (then "...") so that a binary file does not flood the terminal.
std::string quote_input(std::string_view text);

}  // namespace ovoid
