#include "io/options.h"

#include "core/number_text.h"

namespace ovoid::cli {

ArgParser::ArgParser(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)),
      synopsis_(std::move(synopsis)),
      description_(std::move(description)) {}

void ArgParser::flag(const std::string& name, const std::string& help) {
  specs_.push_back({name, "", help, false});
}

void ArgParser::option(const std::string& name, const std::string& metavar,
                       const std::string& help) {
  specs_.push_back({name, metavar, help, true});
}

void ArgParser::positional(const std::string& metavar, int min_count, int max_count) {
  positional_metavar_ = metavar;
  min_positional_ = min_count;
  max_positional_ = max_count;
}

bool ArgParser::parse(const std::vector<std::string>& args, std::ostream& out) {
  const std::string see = " (see 'ovoid " + command_ + " --help')";
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      print_help(out);
      return false;
    }
    if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) {
      std::string name = arg, inline_value;
      bool has_inline = false;
      if (const size_t eq = arg.find('='); eq != std::string::npos) {
        name = arg.substr(0, eq);
        inline_value = arg.substr(eq + 1);
        has_inline = true;
      }
      const Spec* spec = nullptr;
      for (const Spec& s : specs_) {
        if (s.name == name) spec = &s;
      }
      if (!spec) throw UsageError("unknown option '" + name + "'" + see);
      if (values_.count(name)) throw UsageError("option '" + name + "' given twice" + see);
      if (!spec->takes_value) {
        if (has_inline) throw UsageError("option '" + name + "' takes no value" + see);
        values_[name] = "1";
      } else if (has_inline) {
        values_[name] = inline_value;
      } else {
        if (i + 1 >= args.size())
          throw UsageError("option '" + name + "' needs a value " + spec->metavar + see);
        values_[name] = args[++i];
      }
    } else if (arg.size() > 1 && arg[0] == '-' && arg != "-") {
      throw UsageError("unknown option '" + arg + "'" + see);
    } else {
      positionals_.push_back(arg);
    }
  }
  const int n = static_cast<int>(positionals_.size());
  if (n < min_positional_ || n > max_positional_) {
    if (max_positional_ == 0)
      throw UsageError("unexpected argument '" + positionals_.front() + "'" + see);
    throw UsageError(
        std::string(n < min_positional_ ? "missing " : "too many arguments: expected ") +
        positional_metavar_ + see);
  }
  return true;
}

const std::string& ArgParser::required(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) {
    std::string metavar;
    for (const Spec& s : specs_) {
      if (s.name == name) metavar = s.metavar;
    }
    throw UsageError("missing " + name + (metavar.empty() ? "" : " " + metavar) + " (see 'ovoid " +
                     command_ + " --help')");
  }
  return it->second;
}

std::string ArgParser::value(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

void ArgParser::print_help(std::ostream& out) const {
  out << "usage: ovoid " << command_ << ' ' << synopsis_ << "\n\n" << description_ << "\n";
  if (!specs_.empty()) out << "\noptions:\n";
  for (const Spec& s : specs_) {
    std::string left = "  " + s.name + (s.takes_value ? " " + s.metavar : "");
    if (left.size() < 24) left.resize(24, ' ');
    out << left << ' ' << s.help << '\n';
  }
  out << "  --help                 this text\n";
}

std::optional<double> parse_finite(const std::string& text) {
  const NumberText number = read_number(text);
  if (number.error != NumberError::None) return std::nullopt;
  return number.value;
}

std::optional<long> parse_integer(const std::string& text, long low, long high) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || value < low || value > high) return std::nullopt;
  return value;
}

UsageError option_error(const std::string& option, const std::string& what,
                        const std::string& value) {
  return UsageError("option '" + option + "': " + what +
                    (value.empty() ? "" : " (got '" + value + "')"));
}

}  // namespace ovoid::cli
