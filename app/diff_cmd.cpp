// ovoid diff OLD.json NEW.json [--json PATH] [--junit PATH] [--depth-tolerance D]
//
// Compares two `ovoid check --json` reports (anim/report_diff.h): collisions and contacts that
// are new, fixed or changed (frames grown or shrunk, deeper or shallower beyond D). Exit 0: no
// regression; 1: a collision is new or deeper; 2: error (nothing on stdout).
#include <iostream>

#include "anim/report_diff.h"
#include "app/commands.h"
#include "app/diff_junit.h"
#include "io/junit.h"
#include "io/options.h"
#include "io/output.h"

namespace ovoid::cli {

double read_depth_tolerance(const ArgParser& parser) {
  if (!parser.has("--depth-tolerance")) return -1;
  const std::optional<double> d = parse_finite(parser.value("--depth-tolerance"));
  if (!d || *d < 0)
    throw option_error("--depth-tolerance", "expected a depth >= 0 in file units",
                       parser.value("--depth-tolerance"));
  return *d;
}

JUnitSuite diff_junit(const anim::ReportDiff& diff, const std::string& suite,
                      const std::string& classname, const std::string& file) {
  JUnitSuite s{suite, {}};
  for (const anim::AnimationDiff& a : diff.animations) {
    const bool several = diff.animations.size() > 1;
    JUnitCase c{classname, file + (several ? " animation '" + a.animation + "'" : ""),
                0.0,       a.regression(),
                "",        "",
                ""};
    if (c.failed) {
      c.failure_type = "regression";
      c.failure_message = anim::regression_summary(a);
      anim::ReportDiff one{diff.old_file, diff.new_file, {a}};
      c.failure_text = anim::diff_text(one);
    }
    s.cases.push_back(c);
  }
  return s;
}

int run_diff(const Args& args) {
  ArgParser parser(
      "diff", "OLD.json NEW.json [--json PATH] [--junit PATH] [--depth-tolerance D]",
      "Compares two 'ovoid check --json' reports of a clip (before and after a re-export,\n"
      "retarget or re-rig): the collisions and contacts that are new, fixed, or changed\n"
      "(frames grown or shrunk, deeper or shallower by more than D). Pairs are matched by\n"
      "name; a bone renamed between the reports is matched by the pairs it is in and\n"
      "reported. Reports with several animations are matched animation by animation.\n"
      "The table goes to stdout (unless --json -).\n"
      "Exit 0: no regression; 1: a collision is new or deeper (a regression); 2: error.");
  parser.option("--json", "PATH", "write the differences as JSON ('-' for stdout)");
  parser.option("--junit", "PATH", "write a JUnit XML report, one case per animation");
  parser.option("--depth-tolerance", "D",
                "file units a collision's depth must change by to count as deeper or shallower "
                "(default: the NEW report's contact tolerance)");
  parser.positional("OLD.json NEW.json", 2, 2);
  if (!parser.parse(args, std::cout)) return 0;
  anim::DiffOptions options;
  options.depth_tolerance = read_depth_tolerance(parser);
  const std::string old_path = parser.positionals()[0], new_path = parser.positionals()[1];
  const anim::ReportDiff diff = anim::diff_reports(anim::read_report(old_path), old_path,
                                                   anim::read_report(new_path), new_path, options);
  OutputFile json_out(parser.value("--json")), junit_out(parser.value("--junit"));
  (json_out.to_stdout() ? std::cerr : std::cout) << anim::diff_text(diff) << std::flush;
  json_out.write(anim::diff_json(diff).dump(2) + "\n");
  junit_out.write(junit_xml({diff_junit(diff, "ovoid diff", "ovoid.diff", new_path)}));
  return diff.regression() ? 1 : 0;
}

}  // namespace ovoid::cli
