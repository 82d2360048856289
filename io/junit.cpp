#include "io/junit.h"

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

std::string xml_escape(std::string_view text) {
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
        out += "&apos;";
        break;
      default: {
        const auto byte = static_cast<unsigned char>(ch);
        // XML 1.0 (section 2.2, Char) admits no control character but tab, LF and CR.
        out += (byte < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') ? '?' : ch;
      }
    }
  }
  return out;
}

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
    out << "  <testsuite name=\"" << xml_escape(s.name) << "\" tests=\"" << s.cases.size()
        << "\" failures=\"" << failures(s) << "\" errors=\"0\" skipped=\"0\" time=\""
        << seconds_text(seconds(s)) << "\">\n";
    for (const JUnitCase& c : s.cases) {
      out << "    <testcase classname=\"" << xml_escape(c.classname) << "\" name=\""
          << xml_escape(c.name) << "\" time=\"" << seconds_text(c.seconds) << "\"";
      if (!c.failed) {
        out << "/>\n";
        continue;
      }
      out << ">\n      <failure message=\"" << xml_escape(c.failure_message) << "\" type=\""
          << xml_escape(c.failure_type) << "\">" << xml_escape(c.failure_text)
          << "</failure>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
  return out.str();
}

}  // namespace ovoid::cli
