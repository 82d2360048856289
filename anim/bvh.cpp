#include "anim/bvh.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "anim/limits.h"
#include "core/error.h"
#include "core/text.h"

namespace ovoid::anim {
namespace {

/// The BVH pre-validator: a tokenizer over the whole text with line numbers, and the grammar
/// assimp's BVH importer reads (one ROOT, nested JOINTs and End Sites, OFFSET and CHANNELS, then
/// MOTION, Frames, Frame Time and the rows). Everything assimp would allocate from is checked
/// against what the file holds before assimp sees it.
class BvhValidator {
 public:
  BvhValidator(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  BvhFrameCount run() {
    expect("HIERARCHY", "HIERARCHY");
    expect("ROOT", "ROOT");
    node(1);
    expect("MOTION", "MOTION");
    if (channels_ == 0) fail(line_, "CHANNELS", "the hierarchy has no channels");
    expect("Frames:", "Frames");
    const int frames_line = line_;
    BvhFrameCount count;
    const long long declared = frame_count(take("Frames"));
    expect("Frame", "Frame Time");
    expect("Time:", "Frame Time");
    const std::string time = take("Frame Time");
    const double seconds = number(time, "Frame Time");
    if (!(seconds > 0)) fail(line_, "Frame Time", "must be > 0 (got " + time + ")");
    if (!(seconds >= kMinBvhFrameTime && seconds <= kMaxBvhFrameTime)) {
      fail(line_, "Frame Time",
           "must be from 1e-06 s (10^6 fps) to 3600 s (one frame an hour) (got " + time + ")");
    }
    count.fps = frame_rate_of(time, seconds);
    // The rows: every non-empty line after Frame Time holds exactly one value per channel.
    skip_to_line_end();
    while (pos_ < text_.size()) {
      const size_t end = std::min(text_.find('\n', pos_), text_.size());
      int values = 0;
      size_t k = pos_;
      while (k < end) {
        while (k < end && is_space(text_[k])) ++k;
        if (k == end) break;
        const size_t begin = k;
        while (k < end && !is_space(text_[k])) ++k;
        ++values;
        if (values <= channels_) {
          number(text_.substr(begin, k - begin), channel_name(values - 1));
        }
      }
      if (values > 0) {
        ++count.rows;
        if (values != channels_) {
          fail(line_, "frame " + std::to_string(count.rows - 1),
               std::to_string(values) + " values, but the hierarchy has " +
                   std::to_string(channels_) + " channels");
        }
      }
      pos_ = end + 1;
      ++line_;
    }
    if (declared == 0) fail(frames_line, "Frames", "the clip has no frames (got 0)");
    if (count.rows < declared) {
      fail(frames_line, "Frames",
           "the header says " + std::to_string(declared) + " frames but only " +
               std::to_string(count.rows) + " motion rows follow");
    }
    count.declared = static_cast<int>(declared);
    return count;
  }

 private:
  static constexpr int kMaxDepth = 1000;
  static constexpr int kMaxChannelsPerJoint = 6;

  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }

  [[noreturn]] void fail(int line, const std::string& field, const std::string& what) const {
    throw InputError(path_ + ":" + std::to_string(line) + ": field '" + field + "': " + what);
  }

  /// The next whitespace-separated token; "" at the end of the text.
  /// As assimp's tokenizer: a token that begins with a brace is that brace alone ("}}Spine" is
  /// "}", "}", "Spine"); otherwise it runs to the next white space. (fuzz_bvh found that a
  /// mismatch here lets a file through that assimp fails on, leaking its nodes.)
  std::string next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const size_t begin = pos_;
    if (pos_ < text_.size() && (text_[pos_] == '{' || text_[pos_] == '}'))
      return text_.substr(pos_++, 1);
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(begin, pos_ - begin);
  }

  std::string take(const std::string& field) {
    std::string token = next();
    if (token.empty()) fail(line_, field, "the file ends here (truncated?)");
    return token;
  }

  void expect(const char* word, const std::string& field) {
    const std::string token = take(field);
    if (token != word)
      fail(line_, field, std::string("expected '") + word + "' (got '" + shown(token) + "')");
  }

  /// A finite decimal number (what assimp's reader parses: no hexadecimal, inf or nan), with at
  /// most 18 significant digits before the point and 4 in the exponent: assimp's integer parser
  /// throws on 64-bit overflow, and its BVH reader then leaks the nodes it has built (found by
  /// fuzz_bvh, docs/reliability.md).
  double number(const std::string& token, const std::string& field) const {
    size_t i = token[0] == '-' || token[0] == '+' ? 1 : 0;
    bool digits = false;
    while (i < token.size() && token[i] == '0') ++i, digits = true;
    const size_t significant = i;
    while (i < token.size() && is_digit(token[i])) ++i, digits = true;
    if (i - significant > kMaxCountDigits) {
      fail(line_, field,
           "more than " + std::to_string(kMaxCountDigits) + " digits before the point (got '" +
               shown(token) + "')");
    }
    if (i < token.size() && token[i] == '.') {
      ++i;
      while (i < token.size() && is_digit(token[i])) ++i, digits = true;
    }
    if (digits && i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
      size_t j = i + 1;
      if (j < token.size() && (token[j] == '-' || token[j] == '+')) ++j;
      while (j < token.size() && token[j] == '0') ++j;
      const size_t exponent = j;
      while (j < token.size() && is_digit(token[j])) ++j;
      if (j - exponent > 4)
        fail(line_, field, "an exponent of more than 4 digits (got '" + shown(token) + "')");
      if (j > i + 1 && is_digit(token[j - 1])) i = j;
    }
    if (!digits || i != token.size())
      fail(line_, field, "not a number (got '" + shown(token) + "')");
    const double x = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(x)) fail(line_, field, "not finite (got '" + shown(token) + "')");
    return x;
  }

  /// A whole number >= 0 (up to kMaxCountDigits digits; compared with the rows present afterwards).
  long long frame_count(const std::string& token) const {
    const std::optional<long long> count = parse_count(token);
    if (!count) {
      fail(line_, "Frames", "expected a whole number of frames (got '" + shown(token) + "')");
    }
    return *count;
  }

  /// Past the end of the Frame Time line, which must hold nothing more (assimp would read what
  /// follows as the first row, and the rows would be counted one short).
  void skip_to_line_end() {
    const size_t end = std::min(text_.find('\n', pos_), text_.size());
    for (size_t k = pos_; k < end; ++k) {
      if (!is_space(text_[k])) fail(line_, "Frame Time", "more after the frame time on its line");
    }
    pos_ = end == text_.size() ? end : end + 1;
    ++line_;
  }

  std::string channel_name(int k) const { return channel_names_[k]; }

  void offset(const std::string& joint) {
    for (const char* axis : {"x", "y", "z"}) {
      number(take(joint + ".OFFSET"), joint + ".OFFSET." + axis);
    }
  }

  void node(int depth) {
    if (depth > kMaxDepth) fail(line_, "JOINT", "nested deeper than " + std::to_string(kMaxDepth));
    const std::string name = take("JOINT");
    if (name == "{" || name == "}") fail(line_, "JOINT", "a joint needs a name");
    // Names must be unique: assimp applies every motion channel to the first node of its name, so
    // a second "LeftArm" would move the first one and stand still itself.
    const auto [first, inserted] = joint_lines_.try_emplace(name, line_);
    if (!inserted) {
      fail(line_, "JOINT",
           "the name '" + shown(name) + "' is used twice (lines " + std::to_string(first->second) +
               " and " + std::to_string(line_) + "); joint names must be unique");
    }
    expect("{", name);
    while (true) {
      const std::string token = take(name);
      if (token == "}") return;
      if (token == "OFFSET") {
        offset(name);
      } else if (token == "CHANNELS") {
        const std::string count = take(name + ".CHANNELS");
        if (count.size() != 1 || count[0] < '0' || count[0] > '0' + kMaxChannelsPerJoint) {
          fail(line_, name + ".CHANNELS",
               "expected a channel count from 0 to 6 (got '" + shown(count) + "')");
        }
        for (int c = 0; c < count[0] - '0'; ++c) {
          const std::string channel = take(name + ".CHANNELS");
          static const char* const kChannels[] = {"Xposition", "Yposition", "Zposition",
                                                  "Xrotation", "Yrotation", "Zrotation"};
          if (std::none_of(std::begin(kChannels), std::end(kChannels),
                           [&](const char* k) { return channel == k; })) {
            fail(line_, name + ".CHANNELS",
                 "unknown channel '" + shown(channel) + "' (expected X/Y/Z position/rotation)");
          }
          channel_names_.push_back(name + "." + channel);
          ++channels_;
        }
      } else if (token == "JOINT") {
        node(depth + 1);
      } else if (token == "End") {
        expect("Site", name + ".End Site");
        expect("{", name + ".End Site");
        std::string t;
        while ((t = take(name + ".End Site")) != "}") {
          if (t != "OFFSET") fail(line_, name + ".End Site", "unexpected '" + shown(t) + "'");
          offset(name + ".End Site");
        }
      } else {
        fail(line_, name,
             "unexpected '" + shown(token) + "' (expected OFFSET, CHANNELS, JOINT, End Site or })");
      }
    }
  }

  const std::string& path_;
  const std::string& text_;
  size_t pos_ = 0;
  int line_ = 1;
  int channels_ = 0;
  std::vector<std::string> channel_names_;
  std::map<std::string, int> joint_lines_;  // each joint's name and the line that names it
};

}  // namespace

double frame_rate_of(const std::string& token, double seconds) {
  // The decimal exponent of the token's last digit: digits after the point, less the exponent.
  const size_t point = token.find('.');
  const size_t e = token.find_first_of("eE");
  const size_t mantissa_end = e == std::string::npos ? token.size() : e;
  const long decimals = point == std::string::npos || point > mantissa_end
                            ? 0
                            : static_cast<long>(mantissa_end - point - 1);
  const long exponent =
      e == std::string::npos ? 0 : std::strtol(token.c_str() + e + 1, nullptr, 10);
  const double half_unit = 0.5 * std::pow(10.0, static_cast<double>(exponent - decimals));
  const double rate = 1.0 / seconds;
  const double whole = std::round(rate);
  // The comparison itself rounds: allow a few units of double's roundoff of T.
  const double slack = half_unit + 4 * 0x1p-53 * seconds;
  if (whole >= 1 && std::abs(1.0 / whole - seconds) <= slack) return whole;
  return rate;
}

bool has_utf8_bom(std::string_view text) {
  return text.substr(0, 3) == "\xEF\xBB\xBF";
}

bool is_bvh_text(std::string_view text) {
  size_t i = has_utf8_bom(text) ? 3 : 0;
  while (i < text.size() &&
         (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n'))
    ++i;
  return text.substr(i, 9) == "HIERARCHY";
}

bool is_bvh_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[256] = {};
  in.read(head, sizeof head);
  return is_bvh_text(std::string_view(head, static_cast<size_t>(in.gcount())));
}

BvhFrameCount validate_bvh(const std::string& path) {
  // A UTF-8 byte order mark is no part of the text, and a CR alone ends a line as CRLF and LF do
  // (assimp's tokenizer takes all three as white space); line numbers are the file's.
  const std::string bytes = read_whole_file(path);
  std::string text;
  text.reserve(bytes.size());
  for (size_t i = has_utf8_bom(bytes) ? 3 : 0; i < bytes.size(); ++i) {
    const bool lone_cr = bytes[i] == '\r' && (i + 1 == bytes.size() || bytes[i + 1] != '\n');
    text += lone_cr ? '\n' : bytes[i];
  }
  return BvhValidator(path, text).run();
}

}  // namespace ovoid::anim
