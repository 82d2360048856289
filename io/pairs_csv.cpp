#include "io/pairs_csv.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <sstream>

#include "core/error.h"
#include "core/number_text.h"

namespace ovoid::cli {
namespace {

constexpr int kFields = 20;
// A pair row is about 400 bytes; a longer line is not a pair CSV (binary data, a missing line end).
constexpr size_t kMaxLineBytes = size_t{1} << 20;
const char* const kNames[kFields] = {"ax",  "ay",  "az",  "aqw", "aqx", "aqy", "aqz",
                                     "ara", "arb", "arc", "bx",  "by",  "bz",  "bqw",
                                     "bqx", "bqy", "bqz", "bra", "brb", "brc"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

/// The line's comma-separated fields, trimmed, the first kFields of them into `fields`; returns how
/// many there are (more than kFields too). No allocation: this runs once per row.
int split(std::string_view line, std::string_view (&fields)[kFields]) {
  int count = 0;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (count < kFields) {
      fields[count] = trim(line.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    }
    ++count;
    if (comma == std::string_view::npos) return count;
    start = comma + 1;
  }
}

/// The 20 numbers of a plain data row in one pass: every field a decimal number that
/// std::from_chars reads to a finite double, with only spaces or tabs (and a CR) around it — what
/// format_pair_row and most tools write. Returns false on anything else; that row then goes through
/// split and read_number, which read every plain row to the same doubles (read_number's own fast
/// path is this from_chars) and word the error of a bad one, so this changes the speed only. A
/// NUL byte is never a plain row's: it is no digit, sign, point, space or comma.
bool read_plain_row(std::string_view line, double (&v)[kFields]) {
  const char* p = line.data();
  const char* const end = p + line.size();
  for (int i = 0; i < kFields; ++i) {
    while (p != end && (*p == ' ' || *p == '\t')) ++p;
    const std::from_chars_result r = std::from_chars(p, end, v[i]);
    if (r.ec != std::errc() || !std::isfinite(v[i])) return false;
    p = r.ptr;
    while (p != end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    if (i + 1 == kFields) break;
    if (p == end || *p != ',') return false;
    ++p;
  }
  return p == end;
}

double parse_number(std::string_view field, const std::string& name, int line, int index) {
  const NumberText number = read_number(field);
  if (number.error == NumberError::Empty)
    throw input_error(name, line, kNames[index], to_string(number.error));
  if (number.error != NumberError::None)
    throw input_error(name, line, kNames[index], to_string(number.error), quote_input(field));
  return number.value;
}

Ellipsoid parse_ellipsoid(const double* v, int offset, const std::string& name, int line) {
  for (int k = 7; k < 10; ++k) {
    if (!(v[k] > 0)) {
      std::ostringstream got;
      got.precision(17);
      got << v[k];
      throw input_error(name, line, kNames[offset + k], "semi-axis must be > 0", got.str());
    }
  }
  if (v[3] == 0 && v[4] == 0 && v[5] == 0 && v[6] == 0) {
    throw input_error(name, line, std::string(kNames[offset + 3]) + ".." + kNames[offset + 6],
                      "quaternion must not be zero");
  }
  return Ellipsoid(Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Quaterniond(v[3], v[4], v[5], v[6]),
                   Eigen::Vector3d(v[7], v[8], v[9]));
}

}  // namespace

const std::string& pairs_csv_header() {
  static const std::string header = [] {
    std::string h;
    for (int i = 0; i < kFields; ++i) h += (i ? "," : "") + std::string(kNames[i]);
    return h;
  }();
  return header;
}

namespace {

/// Reads the pair CSV line by line from `next_line` (which returns false at the end), calling
/// `on_row` for each pair; only the current line is held.
template <typename NextLine>
void scan_pairs_csv(NextLine next_line, const std::string& name,
                    const std::function<void(const PairRow&)>& on_row) {
  bool seen_header = false;
  int line_number = 0;
  std::string_view raw;
  while (next_line(raw)) {
    ++line_number;
    if (line_number == 1 && raw.substr(0, 3) == "\xEF\xBB\xBF") raw.remove_prefix(3);  // BOM
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    double v[kFields];
    if (!seen_header || !read_plain_row(line, v)) {
      // The general reader: the header, and any row that is not plain (errors included).
      if (line.find('\0') != std::string_view::npos)
        throw input_error(name, line_number, "", "binary data (NUL byte) in a text file");
      std::string_view fields[kFields];
      const int field_count = split(line, fields);
      if (!seen_header) {
        bool ok = field_count == kFields;
        for (int i = 0; ok && i < kFields; ++i) ok = fields[i] == kNames[i];
        if (!ok)
          throw input_error(name, line_number, "", "header must be '" + pairs_csv_header() + "'",
                            quote_input(line));
        seen_header = true;
        continue;
      }
      if (field_count != kFields) {
        throw input_error(
            name, line_number, "",
            "expected " + std::to_string(kFields) + " fields, got " + std::to_string(field_count));
      }
      for (int i = 0; i < kFields; ++i) v[i] = parse_number(fields[i], name, line_number, i);
    }
    on_row(PairRow{line_number, parse_ellipsoid(v, 0, name, line_number),
                   parse_ellipsoid(v + 10, 10, name, line_number)});
  }
  if (!seen_header)
    throw input_error(name, 0, "", "empty file (expected the header '" + pairs_csv_header() + "')");
}

/// Lines of a stream, each at most kMaxLineBytes long, as getline splits them (at '\n'; a last
/// line without one counts), read in blocks of a few MiB: one read call per block instead of one
/// per 8 KiB, and each line a view into the block instead of a copy.
struct StreamLines {
  static constexpr size_t kBlock = size_t{4} << 20;  // > kMaxLineBytes: a whole line fits
  std::istream& in;
  const std::string& name;
  std::vector<char> buffer = std::vector<char>(kBlock);
  size_t begin = 0, end = 0;
  bool at_end = false;
  int line = 0;
  bool operator()(std::string_view& out) {
    while (true) {
      const char* first = buffer.data() + begin;
      const void* newline = std::memchr(first, '\n', end - begin);
      if (newline || (at_end && begin < end)) {
        const size_t length =
            newline ? static_cast<size_t>(static_cast<const char*>(newline) - first) : end - begin;
        ++line;
        check_length(length);
        out = std::string_view(first, length);
        begin += newline ? length + 1 : length;
        return true;
      }
      if (at_end) return false;
      // No whole line left in the block: keep the partial one and read on.
      ++line;
      check_length(end - begin);
      --line;
      std::memmove(buffer.data(), first, end - begin);
      end -= begin;
      begin = 0;
      in.read(buffer.data() + end, static_cast<std::streamsize>(buffer.size() - end));
      if (in.bad()) throw input_error(name, line, "", "read failed");
      const size_t got = static_cast<size_t>(in.gcount());
      end += got;
      at_end = got == 0;
    }
  }
  void check_length(size_t length) const {
    if (length > kMaxLineBytes)
      throw input_error(name, line, "",
                        "the line is longer than " + std::to_string(kMaxLineBytes) +
                            " bytes (a pair row is about 400)");
  }
};

}  // namespace

void for_each_pair_row(std::istream& in, const std::string& name,
                       const std::function<void(const PairRow&)>& on_row) {
  scan_pairs_csv(StreamLines{in, name}, name, on_row);
}

std::vector<PairRow> parse_pairs_csv(std::string_view text, const std::string& name) {
  std::vector<PairRow> rows;
  size_t pos = 0;
  auto next_line = [&](std::string_view& out) {
    if (pos >= text.size()) return false;
    const size_t newline = text.find('\n', pos);
    out = text.substr(pos,
                      newline == std::string_view::npos ? std::string_view::npos : newline - pos);
    pos = newline == std::string_view::npos ? text.size() : newline + 1;
    return true;
  };
  scan_pairs_csv(next_line, name, [&](const PairRow& row) { rows.push_back(row); });
  return rows;
}

void for_each_pair_row(const std::string& path, const std::function<void(const PairRow&)>& on_row) {
  if (path == "-") {
    for_each_pair_row(std::cin, "<stdin>", on_row);
    return;
  }
  if (std::filesystem::is_directory(path))
    throw input_error(path, 0, "", "is a directory, not a CSV file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, 0, "", "cannot open (no such file, or not readable)");
  for_each_pair_row(in, path, on_row);
}

std::vector<PairRow> read_pairs_csv(const std::string& path) {
  std::vector<PairRow> rows;
  for_each_pair_row(path, [&](const PairRow& row) { rows.push_back(row); });
  return rows;
}

std::string format_pair_row(const Ellipsoid& a, const Ellipsoid& b) {
  std::string row;
  char buffer[32];
  auto put = [&](double x) {
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    if (!row.empty()) row += ',';
    row += buffer;
  };
  for (const Ellipsoid* e : {&a, &b}) {
    for (int i = 0; i < 3; ++i) put(e->center()(i));
    put(e->orientation().w());
    put(e->orientation().x());
    put(e->orientation().y());
    put(e->orientation().z());
    for (int i = 0; i < 3; ++i) put(e->radii()(i));
  }
  return row;
}

}  // namespace ovoid::cli
