#include "io/pairs_csv.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "core/error.h"
#include "core/number_text.h"

namespace ovoid::cli {
namespace {

constexpr int kFields = 20;
// About ten million pairs; the whole file is held in memory and validated before any output.
constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{2} << 30;
const char* const kNames[kFields] = {"ax",  "ay",  "az",  "aqw", "aqx", "aqy", "aqz",
                                     "ara", "arb", "arc", "bx",  "by",  "bz",  "bqw",
                                     "bqx", "bqy", "bqz", "bra", "brb", "brc"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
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

std::vector<PairRow> parse_pairs_csv(std::string_view text, const std::string& name) {
  std::vector<PairRow> rows;
  bool seen_header = false;
  int line_number = 0;
  size_t pos = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // UTF-8 byte-order mark
  while (pos < text.size()) {
    const size_t newline = text.find('\n', pos);
    const std::string_view raw = text.substr(
        pos, newline == std::string_view::npos ? std::string_view::npos : newline - pos);
    pos = newline == std::string_view::npos ? text.size() : newline + 1;
    ++line_number;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    if (line.find('\0') != std::string_view::npos)
      throw input_error(name, line_number, "", "binary data (NUL byte) in a text file");
    const std::vector<std::string_view> fields = split(line);
    if (!seen_header) {
      bool ok = fields.size() == kFields;
      for (int i = 0; ok && i < kFields; ++i) ok = fields[i] == kNames[i];
      if (!ok)
        throw input_error(name, line_number, "", "header must be '" + pairs_csv_header() + "'",
                          quote_input(line));
      seen_header = true;
      continue;
    }
    if (fields.size() != kFields) {
      throw input_error(
          name, line_number, "",
          "expected " + std::to_string(kFields) + " fields, got " + std::to_string(fields.size()));
    }
    double v[kFields];
    for (int i = 0; i < kFields; ++i) v[i] = parse_number(fields[i], name, line_number, i);
    rows.push_back(PairRow{line_number, parse_ellipsoid(v, 0, name, line_number),
                           parse_ellipsoid(v + 10, 10, name, line_number)});
  }
  if (!seen_header)
    throw input_error(name, 0, "", "empty file (expected the header '" + pairs_csv_header() + "')");
  return rows;
}

std::vector<PairRow> read_pairs_csv(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    return parse_pairs_csv(text, "<stdin>");
  }
  if (std::filesystem::is_directory(path))
    throw input_error(path, 0, "", "is a directory, not a CSV file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw input_error(path, 0, "", "cannot open (no such file, or not readable)");
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw input_error(path, 0, "", "read failed");
  return parse_pairs_csv(text, path);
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
