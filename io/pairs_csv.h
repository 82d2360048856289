// The pair CSV of `ovoid classify`: a header and one ellipsoid pair per row.
//
// Header (exact, fields separated by commas, spaces around fields allowed):
//   ax,ay,az,aqw,aqx,aqy,aqz,ara,arb,arc,bx,by,bz,bqw,bqx,bqy,bqz,bra,brb,brc
// centre, quaternion w x y z (need not be unit), semi-axes; for ellipsoid a, then b. Blank lines
// and lines starting with '#' are skipped; CRLF line ends are accepted. Every field must be a
// finite decimal (or hexadecimal) floating-point number, read as core/number_text.h reads every
// number (any finite double, subnormals included), semi-axes > 0, quaternions non-zero.
#pragma once

#include <functional>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "core/ellipsoid.h"

namespace ovoid::cli {

struct PairRow {
  int line;  ///< 1-based line number in the file
  Ellipsoid a;
  Ellipsoid b;
};

/// The header line, without a line end.
const std::string& pairs_csv_header();

/// Parses the whole text; throws InputError "NAME:LINE: field 'F': ..." (core/error.h's
/// input_message) at the first bad row.
std::vector<PairRow> parse_pairs_csv(std::string_view text, const std::string& name);

/// Reads and parses a file ("-" is standard input).
std::vector<PairRow> read_pairs_csv(const std::string& path);

/// Reads a file ("-" is standard input) or a stream line by line and calls on_row for each pair
/// as it is read, holding one line at a time (a line longer than 1 MiB is an error); throws
/// InputError as parse_pairs_csv, after on_row has seen the rows before the bad one.
void for_each_pair_row(const std::string& path, const std::function<void(const PairRow&)>& on_row);
void for_each_pair_row(std::istream& in, const std::string& name,
                       const std::function<void(const PairRow&)>& on_row);

/// One CSV row (no line end) with every number printed to round-trip exactly.
std::string format_pair_row(const Ellipsoid& a, const Ellipsoid& b);

}  // namespace ovoid::cli
