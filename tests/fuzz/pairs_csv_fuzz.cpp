// Fuzz target: the pair CSV reader on arbitrary bytes. It must either return rows whose
// ellipsoids are valid or throw InputError naming the input — never crash, hang or throw
// anything else.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "io/pairs_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    for (const ovoid::cli::PairRow& row : ovoid::cli::parse_pairs_csv(text, "fuzz.csv")) {
      if (row.line < 2 || !(row.a.min_radius() > 0) || !(row.b.min_radius() > 0)) std::abort();
    }
  } catch (const ovoid::InputError& e) {
    if (std::string_view(e.what()).substr(0, 8) != "fuzz.csv") std::abort();
  }
  return 0;
}
