// The JUnit XML writer (io/junit.h) read back by an independent parser (expat): well-formed,
// only the schema's elements and attributes, the counts it states are the counts it holds, and
// names that XML reserves come back as written.
#include "io/junit.h"
#include "core/text.h"

#include <catch2/catch.hpp>

#include "tests/support/junit_schema.h"

using ovoid::cli::JUnitCase;
using ovoid::cli::JUnitSuite;

TEST_CASE("JUnit XML parses, counts its cases and failures, and escapes names", "[cli][junit]") {
  const std::string awkward = "clips/<a&b> \"quoted\" 'single'.bvh";
  JUnitSuite check{"ovoid check", {}};
  check.cases.push_back({"ovoid.check", "clean.bvh", 0.25, false, "", "", ""});
  check.cases.push_back({"ovoid.check", awkward, 1.5, true, "collision",
                         "1 colliding pair: L&R-Spine frames 3-7 (depth 1 < 2 cm)",
                         "a]]>b\n<tag/> & \"x\"\n"});
  check.cases.push_back({"ovoid.check", "bell\x07.bvh", 0.0, true, "collision", "x", "y"});
  JUnitSuite render{"ovoid render --compare", {}};
  for (int i = 0; i < 4; ++i)
    render.cases.push_back({"ovoid.render", "frame-0000" + std::to_string(i) + ".png", 0.0, i == 2,
                            "image-differs", "frame 2: differs", ""});
  const std::string xml = ovoid::cli::junit_xml({check, render});
  CAPTURE(xml);
  const ovoid::test::XmlDocument doc = ovoid::test::parse_xml(xml);
  REQUIRE(doc.error.empty());
  REQUIRE(doc.root);
  CHECK(ovoid::test::junit_violations(*doc.root).empty());
  CHECK(doc.root->name == "testsuites");
  CHECK(doc.root->attributes.at("tests") == "7");
  CHECK(doc.root->attributes.at("failures") == "3");
  const auto suites = doc.root->all("testsuite");
  REQUIRE(suites.size() == 2);
  CHECK(suites[0]->attributes.at("tests") == "3");
  CHECK(suites[0]->attributes.at("failures") == "2");
  CHECK(suites[1]->attributes.at("tests") == "4");
  CHECK(suites[1]->attributes.at("failures") == "1");
  CHECK(suites[0]->attributes.at("time") == "1.750");
  const auto cases = doc.root->all("testcase");
  REQUIRE(cases.size() == 7);
  // Escaped on the way out, the same text on the way in.
  CHECK(cases[1]->attributes.at("name") == awkward);
  const auto failures = cases[1]->all("failure");
  REQUIRE(failures.size() == 1);
  CHECK(failures[0]->attributes.at("message") ==
        "1 colliding pair: L&R-Spine frames 3-7 (depth 1 < 2 cm)");
  CHECK(failures[0]->attributes.at("type") == "collision");
  CHECK(failures[0]->text == "a]]>b\n<tag/> & \"x\"\n");
  // A control character XML 1.0 cannot hold becomes '?'.
  CHECK(cases[2]->attributes.at("name") == "bell?.bvh");
  CHECK(cases[0]->all("failure").empty());
  CHECK(ovoid::escape_markup("a<b>&\"'\x01") == "a&lt;b&gt;&amp;&quot;&#39;?");
}

TEST_CASE("the schema check catches what the JUnit schema forbids", "[cli][junit]") {
  // The checker must itself be able to fail: a wrong count, an unknown element, a misplaced one.
  const char* bad[] = {
      "<testsuites tests=\"2\" failures=\"0\"><testsuite name=\"s\" tests=\"1\">"
      "<testcase name=\"a\" classname=\"c\"/></testsuite></testsuites>",
      "<testsuites><testsuite name=\"s\" tests=\"1\"><testcase name=\"a\" classname=\"c\">"
      "<oops/></testcase></testsuite></testsuites>",
      "<testsuites><testcase name=\"a\" classname=\"c\"/></testsuites>",
      "<testsuites><testsuite name=\"s\" tests=\"1\"><testcase name=\"a\"/></testsuite>"
      "</testsuites>",
  };
  for (const char* text : bad) {
    CAPTURE(text);
    const ovoid::test::XmlDocument doc = ovoid::test::parse_xml(text);
    REQUIRE(doc.error.empty());
    CHECK_FALSE(ovoid::test::junit_violations(*doc.root).empty());
  }
  CHECK_FALSE(ovoid::test::parse_xml("<testsuites><testsuite></testsuites>").error.empty());
}
