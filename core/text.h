// Small text helpers the input boundaries share (file readers, validators, messages): lower case,
// a file's lower-cased extension, a token as shown in an error message, whole-number counts, and
// reading a whole file. Header-only; ASCII only (no locale: std::tolower on unsigned char values).
#pragma once

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "core/error.h"

namespace ovoid {

/// Longest token an error message shows before "...": enough to recognise it, short enough that a
/// binary file read as text does not flood the terminal.
inline constexpr size_t kShownTokenLength = 40;

/// Most decimal digits a count (frames, elements, vertices) may have: every 18-digit number fits in
/// a 64-bit integer (< 9.2 * 10^18), and assimp's integer parser throws past 64 bits.
inline constexpr size_t kMaxCountDigits = 18;

/// s with A–Z mapped to a–z.
inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// The extension of path with its dot, lower-cased (".bvh"); "" when it has none.
inline std::string lower_extension(const std::string& path) {
  return lower(std::filesystem::path(path).extension().string());
}

/// Text as HTML or XML character data or an attribute value: &, <, >, " and ' as references
/// (&#39;, which both read), and each control byte but tab, LF and CR as '?' (XML 1.0 section
/// 2.2, Char, admits no other; HTML calls them parse errors). The review page (view/) and the
/// JUnit reports (io/junit.h) write every text through it.
inline std::string escape_markup(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default: {
        const auto byte = static_cast<unsigned char>(ch);
        out += (byte < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') ? '?' : ch;
      }
    }
  }
  return out;
}

/// The first kShownTokenLength bytes of token, each control or non-ASCII byte shown as '?', and
/// "..." when it was longer: what an error message puts between quotes.
inline std::string shown(std::string_view token) {
  std::string s;
  for (const char c : token.substr(0, kShownTokenLength)) {
    const auto byte = static_cast<unsigned char>(c);
    s += byte < 0x20 || byte >= 0x7f ? '?' : c;
  }
  return token.size() > kShownTokenLength ? s + "..." : s;
}

/// shown(token) between single quotes (not "quoted": std::quoted would win by ADL).
inline std::string in_quotes(std::string_view token) {
  return "'" + shown(token) + "'";
}

/// True when c is a decimal digit (ASCII, whatever the locale).
inline bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

/// The value of a whole number >= 0 written as 1 to kMaxCountDigits decimal digits (no sign, no
/// point, no exponent); nullopt for anything else.
inline std::optional<long long> parse_count(std::string_view token) {
  if (token.empty() || token.size() > kMaxCountDigits ||
      !std::all_of(token.begin(), token.end(), is_digit)) {
    return std::nullopt;
  }
  long long value = 0;
  for (const char c : token) value = value * 10 + (c - '0');
  return value;
}

/// The bytes of the file at path. Throws InputError "PATH: cannot open" when it cannot be read.
inline std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path + ": cannot open");
  // One allocation of the file's size and one read; what a stream of unknown size (a pipe, a
  // file that grows meanwhile) holds beyond it is appended.
  const std::streamoff size = in.tellg();
  std::string text;
  if (size > 0) {
    text.resize(static_cast<size_t>(size));
    in.seekg(0);
    in.read(text.data(), size);
    text.resize(static_cast<size_t>(in.gcount()));
    if (in.gcount() < size) return text;
  } else {
    in.seekg(0);
  }
  in.clear();
  std::stringstream rest;
  rest << in.rdbuf();
  return text + rest.str();
}

}  // namespace ovoid
