// Output files of the `ovoid` commands and the benchmark programs.
//
// A command opens its outputs before it prints anything (issue 11, defect 7): OutputFile opens
// the path when it is made, so that a --json or --out that cannot be written is an error while
// stdout is still empty, and the results are written into the open file at the end. The order in
// a command: read and validate the inputs (no output file is created for bad input), open the
// outputs, compute, print and write.
#pragma once

#include <fstream>
#include <string>

namespace ovoid::cli {

/// Opens PATH for writing ("-" is stdout; missing parent folders are created) and writes text;
/// throws InputError naming the path.
void write_text(const std::string& path, const std::string& text);

/// An output opened now and written later. "-" is stdout; an empty path is no output (write does
/// nothing), for an option that was not given.
class OutputFile {
 public:
  /// Opens the path (creating missing parent folders); throws InputError "PATH: cannot open for
  /// writing (...)" naming the path.
  explicit OutputFile(std::string path);

  bool enabled() const { return !path_.empty(); }
  bool to_stdout() const { return path_ == "-"; }
  const std::string& path() const { return path_; }

  /// Writes text and flushes; throws InputError naming the path when the write fails.
  void write(const std::string& text);
  /// Closes and removes the file (not stdout): for a command that fails after opening it, so
  /// that bad input leaves no output file.
  void discard();

 private:
  std::string path_;
  std::ofstream file_;
};

/// Makes folder DIR (and its parents) and checks that a file can be created in it, by creating
/// and removing a probe file; throws InputError naming DIR. For commands whose output is a folder.
void prepare_output_dir(const std::string& dir);

}  // namespace ovoid::cli
