// JUnit XML, the test-report format that CI test reporters read (Jenkins' JUnit plugin, GitLab's
// `artifacts:reports:junit`, GitHub actions such as dorny/test-reporter): `ovoid check`,
// `ovoid diff` and `ovoid render --compare` write one with --junit PATH.
//
// The elements and attributes are those of the JUnit schema that these readers share (Ant's
// JUnit task's, as in the Jenkins xunit plugin's junit-10.xsd):
//   <testsuites name tests failures errors time>
//     <testsuite name tests failures errors skipped time>
//       <testcase classname name time>
//         <failure message type>TEXT</failure>        (only for a failed case)
//       </testcase>
//     </testsuite>
//   </testsuites>
// Text and attribute values are XML-escaped (& < > " '); bytes XML 1.0 cannot carry (control
// characters other than tab, line feed, carriage return) become '?'.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ovoid::cli {

/// One test case: a checked file (or one animation of it), a compared frame, a diffed report.
struct JUnitCase {
  std::string classname;  ///< e.g. "ovoid.check"
  std::string name;       ///< e.g. the file and animation
  double seconds = 0.0;   ///< time spent on it
  bool failed = false;
  std::string failure_type;     ///< e.g. "collision", "regression", "image-differs"
  std::string failure_message;  ///< one line: what failed (pairs and frames)
  std::string failure_text;     ///< the details, one item a line
};

/// A suite: one command run.
struct JUnitSuite {
  std::string name;  ///< e.g. "ovoid check"
  std::vector<JUnitCase> cases;
};

/// The XML document (UTF-8, with its declaration) of one <testsuites> holding the suites, with
/// the tests / failures / errors counts and the summed times filled in.
std::string junit_xml(const std::vector<JUnitSuite>& suites);

}  // namespace ovoid::cli
