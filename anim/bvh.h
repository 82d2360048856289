// ovoid::anim::read_bvh / validate_bvh — ovoid's BVH reader: the text checked and read in double.
//
// read_bvh reads a BVH file itself (issue 15): hierarchy, channels and every motion value in
// double precision (std::from_chars, correctly rounded), in one pass that also checks it.
// import_character builds BVH characters from it; assimp no longer reads BVH for them (it stored
// keys in single precision: forward kinematics differed from a double reference by ~3e-6 of the
// body's size). validate_bvh is the same pass without keeping the values, for the other readers
// that hand a BVH to assimp (import_mesh).
//
// assimp's BVH importer allocates what the header declares and reads values across row ends, so
// a file reaches it only once its grammar and counts are known good: one ROOT, JOINT nesting up to
// 1000 deep, OFFSET with 3 numbers, CHANNELS with 0 to 6 known channels, End Site, MOTION with
// "Frames: N" (N >= 1) and "Frame Time: T" (T > 0), and at least N rows of exactly one finite
// decimal number per channel; joint names unique. A UTF-8 byte order mark and CR-only line ends
// are accepted. Every reader that hands a file to assimp calls
// it for every file that is BVH by content, whatever its name (import_character, import_mesh).
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace ovoid::anim {

/// The (frames declared, motion rows present) of a BVH text; rows counts non-empty lines after
/// "Frame Time:".
struct BvhFrameCount {
  int declared = 0;
  int rows = 0;
  /// Frames per second, read from the Frame Time as written, in double (see frame_rate_of).
  double fps = 0.0;
};

/// A channel of a BVH joint, as its CHANNELS line names it.
enum class BvhChannel : unsigned char {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

/// One node of the hierarchy: a ROOT or JOINT, or an End Site (named "EndSite_" + its parent's
/// name, as assimp named them, so that reports keep their joint names).
struct BvhJoint {
  std::string name;
  int parent = -1;  ///< index in BvhFile::joints (parents come first: pre-order, file order)
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< OFFSET, file units
  std::vector<BvhChannel> channels;                  ///< in the order of its CHANNELS line
  int first_value = 0;  ///< the column of its first channel in a motion row
  bool end_site = false;
};

/// A whole BVH file, read.
struct BvhFile {
  std::vector<BvhJoint> joints;
  BvhFrameCount count;
  int channels = 0;  ///< values per motion row
  /// The first min(declared, rows) motion rows (declared, since fewer rows are an error), row by
  /// row, `channels` values each, exactly as written (degrees for rotations).
  std::vector<double> values;
  int frames() const { return channels > 0 ? static_cast<int>(values.size() / channels) : 0; }
};

/// Reads and checks the BVH file at path (errors as validate_bvh's).
BvhFile read_bvh(const std::string& path);

/// The frame rate a BVH "Frame Time: T" line means, T as written (token) and as read (seconds).
/// A frame time is 1 / fps rounded to the digits it shows: 0.0333333 is 1/30 to seven decimals,
/// and 1 / 0.0333333 = 30.00003 (or assimp's single-precision 29.999998) would put frame k at
/// k × 0.0333333 s instead of k / 30. So when a whole rate n has a frame time 1 / n that rounds to
/// the written digits (|1/n − T| no more than half a unit of T's last digit), the rate is n;
/// otherwise it is 1 / T in double (29.97 fps stays 29.97...).
double frame_rate_of(const std::string& token, double seconds);

/// True when text begins with the UTF-8 byte order mark EF BB BF (assimp's BVH reader refuses it).
bool has_utf8_bom(std::string_view text);

/// True when text (the start of a file) is BVH by content, as assimp detects it: the keyword
/// HIERARCHY after a byte order mark, if any, and any white space. The file's name does not matter
/// (a BVH named clip.txt is BVH).
bool is_bvh_text(std::string_view text);
/// is_bvh_text on the first bytes of the file at path (false when it cannot be read).
bool is_bvh_file(const std::string& path);

/// Checks the BVH file at path and counts its frames. Throws InputError
/// "FILE:LINE: field 'NAME': what is wrong" (fields: keywords, JOINT.OFFSET.x, JOINT.Xrotation,
/// "frame K", Frames, Frame Time).
BvhFrameCount validate_bvh(const std::string& path);

}  // namespace ovoid::anim
