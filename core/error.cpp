#include "core/error.h"

namespace ovoid {

std::string input_message(std::string_view file, int line, std::string_view field,
                          std::string_view what, std::string_view got) {
  std::string message(file);
  if (line > 0) message += ":" + std::to_string(line);
  message += ": ";
  if (!field.empty()) message += "field '" + std::string(field) + "': ";
  message += what;
  if (!got.empty()) message += " (got " + std::string(got) + ")";
  return message;
}

InputError input_error(std::string_view file, int line, std::string_view field,
                       std::string_view what, std::string_view got) {
  return InputError(input_message(file, line, field, what, got));
}

std::string quote_input(std::string_view text) {
  constexpr size_t kShown = 40;
  std::string out = "'";
  for (const char c : text.substr(0, kShown))
    out += (static_cast<unsigned char>(c) < 32 || c == 127) ? '?' : c;
  if (text.size() > kShown) out += "...";
  return out + "'";
}

}  // namespace ovoid
