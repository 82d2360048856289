// ovoid::InputError — the one exception type for invalid input.
//
// Thrown at a boundary (the Ellipsoid constructor, a file reader, an option parser) when what came
// in cannot be used. what() names the file, line and field wherever they are known, in the form
// "FILE:LINE: field 'NAME': what is wrong (got VALUE)". Internal invariants use assert instead.
#pragma once

#include <stdexcept>
#include <string>

namespace ovoid {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace ovoid
