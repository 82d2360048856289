// Output files of the `ovoid` commands and the benchmark programs.
#pragma once

#include <string>

namespace ovoid::cli {

/// Opens PATH for writing ("-" is stdout; missing parent folders are created) and writes text;
/// throws InputError naming the path.
void write_text(const std::string& path, const std::string& text);

}  // namespace ovoid::cli
