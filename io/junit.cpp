#include "io/junit.h"
#include "core/text.h"

#include <cstdio>
#include <sstream>

namespace ovoid::cli {
namespace {

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", seconds > 0 ? seconds : 0.0);
  return buffer;
}

int failures(const JUnitSuite& suite) {
  int n = 0;
  for (const JUnitCase& c : suite.cases) n += c.failed ? 1 : 0;
  return n;
}

double seconds(const JUnitSuite& suite) {
  double s = 0;
  for (const JUnitCase& c : suite.cases) s += c.seconds;
  return s;
}

}  // namespace

std::string junit_xml(const std::vector<JUnitSuite>& suites) {
  int tests = 0, failed = 0;
  double total = 0;
  for (const JUnitSuite& s : suites) {
    tests += static_cast<int>(s.cases.size());
    failed += failures(s);
    total += seconds(s);
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"ovoid\" tests=\"" << tests << "\" failures=\"" << failed
      << "\" errors=\"0\" time=\"" << seconds_text(total) << "\">\n";
  for (const JUnitSuite& s : suites) {
    out << "  <testsuite name=\"" << escape_markup(s.name) << "\" tests=\"" << s.cases.size()
        << "\" failures=\"" << failures(s) << "\" errors=\"0\" skipped=\"0\" time=\""
        << seconds_text(seconds(s)) << "\">\n";
    for (const JUnitCase& c : s.cases) {
      out << "    <testcase classname=\"" << escape_markup(c.classname) << "\" name=\""
          << escape_markup(c.name) << "\" time=\"" << seconds_text(c.seconds) << "\"";
      if (!c.failed) {
        out << "/>\n";
        continue;
      }
      out << ">\n      <failure message=\"" << escape_markup(c.failure_message) << "\" type=\""
          << escape_markup(c.failure_type) << "\">" << escape_markup(c.failure_text)
          << "</failure>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
  return out.str();
}

}  // namespace ovoid::cli
