// The option parser of the `ovoid` subcommands and of the programs that share their options
// (bench/study.cpp): declared options, --help, and the one wording of a usage error.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ovoid::cli {

/// A command's arguments, without the program and subcommand names.
using Args = std::vector<std::string>;

/// A command-line mistake (unknown option, missing value, wrong argument count). Exit code 2.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

/// Declares a subcommand's options, parses them and prints its --help.
class ArgParser {
 public:
  ArgParser(std::string command, std::string synopsis, std::string description);
  /// A boolean flag such as --quick.
  void flag(const std::string& name, const std::string& help);
  /// An option taking one value such as --method M.
  void option(const std::string& name, const std::string& metavar, const std::string& help);
  /// Positional arguments: their metavar and how many (min..max).
  void positional(const std::string& metavar, int min_count, int max_count);

  /// Parses args (without the subcommand name). Returns false when --help was asked for and the
  /// help was printed to out. Throws UsageError on anything it does not know.
  bool parse(const std::vector<std::string>& args, std::ostream& out);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  std::string value(const std::string& name, const std::string& fallback = "") const;
  /// The value of an option the command cannot do without; a UsageError "missing NAME METAVAR"
  /// when it was not given or given empty.
  const std::string& required(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  void print_help(std::ostream& out) const;

 private:
  struct Spec {
    std::string name, metavar, help;
    bool takes_value;
  };
  std::string command_, synopsis_, description_;
  std::vector<Spec> specs_;
  std::string positional_metavar_;
  int min_positional_ = 0, max_positional_ = 0;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
};

/// The whole of `text` as a finite number, read as core/number_text.h reads every number (every
/// finite double, subnormals included), or nullopt: empty, trailing characters, beyond the largest
/// double, NaN or Inf. Commands word their own messages around it.
std::optional<double> parse_finite(const std::string& text);

/// The whole of `text` as an integer in [low, high] (std::stol's syntax), or nullopt.
std::optional<long> parse_integer(const std::string& text, long low, long high);

/// The one wording of a bad option value: "option 'OPTION': WHAT (got 'VALUE')" (no "got" part when
/// value is empty), as ArgParser words its own errors.
UsageError option_error(const std::string& option, const std::string& what,
                        const std::string& value = "");

}  // namespace ovoid::cli
