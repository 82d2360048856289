#include "anim/bvh.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "anim/limits.h"
#include "core/error.h"
#include "core/text.h"

namespace ovoid::anim {
namespace {

/// The BVH reader and checker: a tokenizer over the whole text with line numbers, and the grammar
/// of BVH as assimp's importer also reads it (one ROOT, nested JOINTs and End Sites, OFFSET and
/// CHANNELS, then MOTION, Frames, Frame Time and the rows). With an output it keeps the hierarchy
/// and the values (read_bvh); without, it only checks (validate_bvh, for the readers that still
/// hand a BVH to assimp: every count is checked against what the file holds first).
class BvhValidator {
 public:
  /// out: where the hierarchy and the values go (nullptr: check only).
  BvhValidator(const std::string& path, const std::string& text, BvhFile* out)
      : path_(path), text_(text), out_(out) {}

  BvhFrameCount run() {
    expect("HIERARCHY", "HIERARCHY");
    expect("ROOT", "ROOT");
    node(1, -1);
    // A row holds the joints' values in the order of the joints (assimp's), whatever the
    // position of each CHANNELS line among the joint's children.
    static const char* const kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                                "Xrotation", "Yrotation", "Zrotation"};
    for (BvhJoint& joint : joints_) {
      joint.first_value = static_cast<int>(channel_names_.size());
      for (const BvhChannel c : joint.channels) {
        channel_names_.push_back(joint.name + "." + kChannelNames[static_cast<int>(c)]);
        column_turns_.push_back(c >= BvhChannel::Xrotation);
      }
    }
    expect("MOTION", "MOTION");
    if (channels_ == 0) fail(line_, "CHANNELS", "the hierarchy has no channels");
    expect("Frames:", "Frames");
    const int frames_line = line_;
    BvhFrameCount count;
    const long long declared = frame_count(take("Frames"));
    expect("Frame", "Frame Time");
    expect("Time:", "Frame Time");
    const std::string time(take("Frame Time"));
    const double seconds = number(time, "Frame Time");
    if (!(seconds > 0)) fail(line_, "Frame Time", "must be > 0 (got " + time + ")");
    if (!(seconds >= kMinBvhFrameTime && seconds <= kMaxBvhFrameTime)) {
      fail(line_, "Frame Time",
           "must be from 1e-06 s (10^6 fps) to 3600 s (one frame an hour) (got " + time + ")");
    }
    count.fps = frame_rate_of(time, seconds);
    if (out_ != nullptr) {
      out_->channels = channels_;
      // At most one value a byte of what follows (each value takes two bytes or more).
      out_->values.reserve(static_cast<size_t>(
          std::min<long long>(declared * channels_, static_cast<long long>(text_.size() - pos_))));
    }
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
          const double x = number(text_.substr(begin, k - begin), channel_name(values - 1));
          check_magnitude(x, column_turns_[values - 1] ? kMaxBvhAngle : kMaxBvhLength,
                          channel_name(values - 1), text_.substr(begin, k - begin));
          if (out_ != nullptr && count.rows < declared) out_->values.push_back(x);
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
    if (out_ != nullptr) {
      out_->count = count;
      out_->joints = std::move(joints_);
    }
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
  std::string_view next() {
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

  std::string_view take(const std::string& field) {
    std::string_view token = next();
    if (token.empty()) fail(line_, field, "the file ends here (truncated?)");
    return token;
  }

  void expect(const char* word, const std::string& field) {
    const std::string_view token = take(field);
    if (token != word)
      fail(line_, field, std::string("expected '") + word + "' (got '" + shown(token) + "')");
  }

  /// A finite decimal number (what assimp's reader parses: no hexadecimal, inf or nan), with at
  /// most 18 significant digits before the point and 4 in the exponent: assimp's integer parser
  /// throws on 64-bit overflow, and its BVH reader then leaks the nodes it has built (found by
  /// fuzz_bvh, docs/reliability.md).
  double number(std::string_view token, const std::string& field) const {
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
    // from_chars: correctly rounded as strtod is, without a copy of the token or the locale.
    double x = 0.0;
    const char* begin = token.data() + (token[0] == '+' ? 1 : 0);
    const std::from_chars_result parsed = std::from_chars(begin, token.data() + token.size(), x);
    if (parsed.ec == std::errc::result_out_of_range) {
      x = std::strtod(std::string(token).c_str(), nullptr);  // underflow to 0, or overflow
    }
    if (!std::isfinite(x)) fail(line_, field, "not finite (got '" + shown(token) + "')");
    return x;
  }

  /// A whole number >= 0 (up to kMaxCountDigits digits; compared with the rows present afterwards).
  long long frame_count(std::string_view token) const {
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

  const std::string& channel_name(int k) const { return channel_names_[k]; }

  Eigen::Vector3d offset(const std::string& joint) {
    Eigen::Vector3d v;
    int k = 0;
    for (const char* axis : {"x", "y", "z"}) {
      const std::string_view token = take(joint + ".OFFSET");
      const std::string field = joint + ".OFFSET." + axis;
      v[k] = number(token, field);
      check_magnitude(v[k++], kMaxBvhLength, field, token);
    }
    return v;
  }

  /// Beyond limits.h's bounds a BVH value is corruption, or a unit no check can use: the
  /// certified test's polynomials in such lengths overflow double.
  void check_magnitude(double x, double bound, const std::string& field,
                       std::string_view token) const {
    if (std::abs(x) > bound) {
      std::ostringstream limit;
      limit << bound << (bound == kMaxBvhAngle ? " degrees" : " file units");
      fail(line_, field, "beyond " + limit.str() + " in magnitude (got '" + shown(token) + "')");
    }
  }

  /// Adds a node and returns its index.
  int add_joint(const std::string& name, int parent, bool end_site) {
    BvhJoint joint;
    joint.name = name;
    joint.parent = parent;
    joint.end_site = end_site;
    joints_.push_back(std::move(joint));
    return static_cast<int>(joints_.size()) - 1;
  }

  void node(int depth, int parent) {
    if (depth > kMaxDepth) fail(line_, "JOINT", "nested deeper than " + std::to_string(kMaxDepth));
    const std::string name(take("JOINT"));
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
    const int self = add_joint(name, parent, false);
    std::vector<BvhChannel> list;  // this joint's channels
    bool has_channels_line = false;
    while (true) {
      const std::string_view token = take(name);
      if (token == "}") {
        joints_[self].channels = std::move(list);
        return;
      }
      if (token == "OFFSET") {
        const Eigen::Vector3d v = offset(name);
        joints_[self].offset = v;
      } else if (token == "CHANNELS") {
        const std::string_view count = take(name + ".CHANNELS");
        if (has_channels_line) {
          fail(line_, name + ".CHANNELS", "a second CHANNELS line for the same joint");
        }
        has_channels_line = true;
        if (count.size() != 1 || count[0] < '0' || count[0] > '0' + kMaxChannelsPerJoint) {
          fail(line_, name + ".CHANNELS",
               "expected a channel count from 0 to 6 (got '" + shown(count) + "')");
        }
        for (int c = 0; c < count[0] - '0'; ++c) {
          const std::string_view channel = take(name + ".CHANNELS");
          static const char* const kChannels[] = {"Xposition", "Yposition", "Zposition",
                                                  "Xrotation", "Yrotation", "Zrotation"};
          const auto known = std::find_if(std::begin(kChannels), std::end(kChannels),
                                          [&](const char* k) { return channel == k; });
          if (known == std::end(kChannels)) {
            fail(line_, name + ".CHANNELS",
                 "unknown channel '" + shown(channel) + "' (expected X/Y/Z position/rotation)");
          }
          const auto type = static_cast<BvhChannel>(known - std::begin(kChannels));
          if (std::find(list.begin(), list.end(), type) != list.end()) {
            fail(line_, name + ".CHANNELS",
                 "channel '" + shown(channel) + "' listed twice for the same joint");
          }
          list.push_back(type);
          ++channels_;
        }
      } else if (token == "JOINT") {
        node(depth + 1, self);
      } else if (token == "End") {
        expect("Site", name + ".End Site");
        expect("{", name + ".End Site");
        const int site = add_joint("EndSite_" + name, self, true);
        std::string_view t;
        while ((t = take(name + ".End Site")) != "}") {
          if (t != "OFFSET") fail(line_, name + ".End Site", "unexpected '" + shown(t) + "'");
          const Eigen::Vector3d v = offset(name + ".End Site");
          joints_[site].offset = v;
        }
      } else {
        fail(line_, name,
             "unexpected '" + shown(token) + "' (expected OFFSET, CHANNELS, JOINT, End Site or })");
      }
    }
  }

  const std::string& path_;
  std::string_view text_;
  BvhFile* out_ = nullptr;
  size_t pos_ = 0;
  int line_ = 1;
  int channels_ = 0;
  std::vector<BvhJoint> joints_;            // the hierarchy, in file order
  std::vector<std::string> channel_names_;  // per row column: "JOINT.Xrotation"
  std::vector<char> column_turns_;          // per row column: a rotation channel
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

namespace {

/// The text of a BVH file as its reader takes it: without a UTF-8 byte order mark, and with a CR
/// alone ending a line as CRLF and LF do (assimp's tokenizer takes all three as white space); line
/// numbers are the file's.
std::string bvh_text(const std::string& path) {
  std::string text = read_whole_file(path);
  if (has_utf8_bom(text)) text.erase(0, 3);
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) text[i] = '\n';
  }
  return text;
}

}  // namespace

BvhFile read_bvh(const std::string& path) {
  const std::string text = bvh_text(path);
  BvhFile file;
  BvhValidator(path, text, &file).run();
  return file;
}

BvhFrameCount validate_bvh(const std::string& path) {
  const std::string text = bvh_text(path);
  return BvhValidator(path, text, nullptr).run();
}

}  // namespace ovoid::anim
