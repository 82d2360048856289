// JUnit XML read back for tests: parsed by expat (an XML parser independent of the writer), then
// held against the element and attribute names of the JUnit schema CI reporters read (Ant's
// JUnit report format as the Jenkins xunit plugin's junit-10.xsd spells it; GitLab and GitHub's
// reporters read the same elements). The including target links EXPAT::EXPAT.
#pragma once

#include <expat.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace ovoid::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;  ///< character data directly inside, concatenated
  XmlElement* parent = nullptr;

  std::vector<const XmlElement*> all(const std::string& element) const {
    std::vector<const XmlElement*> found;
    if (name == element) found.push_back(this);
    for (const auto& c : children) {
      const std::vector<const XmlElement*> more = c->all(element);
      found.insert(found.end(), more.begin(), more.end());
    }
    return found;
  }
};

struct XmlDocument {
  std::unique_ptr<XmlElement> root;
  std::string error;  ///< empty when the text is well-formed XML
};

inline XmlDocument parse_xml(const std::string& text) {
  struct State {
    XmlDocument doc;
    XmlElement* current = nullptr;
  } state;
  XML_Parser parser = XML_ParserCreate("UTF-8");
  XML_SetUserData(parser, &state);
  XML_SetElementHandler(
      parser,
      [](void* data, const XML_Char* name, const XML_Char** attributes) {
        auto* s = static_cast<State*>(data);
        auto element = std::make_unique<XmlElement>();
        element->name = name;
        for (int i = 0; attributes[i] != nullptr; i += 2)
          element->attributes[attributes[i]] = attributes[i + 1];
        element->parent = s->current;
        XmlElement* raw = element.get();
        if (s->current == nullptr) {
          s->doc.root = std::move(element);
        } else {
          s->current->children.push_back(std::move(element));
        }
        s->current = raw;
      },
      [](void* data, const XML_Char*) {
        auto* s = static_cast<State*>(data);
        s->current = s->current->parent;
      });
  XML_SetCharacterDataHandler(parser, [](void* data, const XML_Char* chars, int length) {
    auto* s = static_cast<State*>(data);
    if (s->current != nullptr) s->current->text.append(chars, static_cast<std::size_t>(length));
  });
  if (XML_Parse(parser, text.data(), static_cast<int>(text.size()), 1) == XML_STATUS_ERROR) {
    state.doc.error = std::string(XML_ErrorString(XML_GetErrorCode(parser))) + " at line " +
                      std::to_string(XML_GetCurrentLineNumber(parser));
  }
  XML_ParserFree(parser);
  return std::move(state.doc);
}

/// The schema's violations in the document (empty: conforming): element names and where they
/// may appear, attribute names per element, the required attributes, and the counts the
/// <testsuites> and <testsuite> attributes state against the cases and failures they hold.
inline std::vector<std::string> junit_violations(const XmlElement& root) {
  static const std::map<std::string, std::set<std::string>> kChildren = {
      {"testsuites", {"testsuite"}},
      {"testsuite", {"properties", "testcase", "system-out", "system-err"}},
      {"properties", {"property"}},
      {"property", {}},
      {"testcase", {"skipped", "error", "failure", "system-out", "system-err"}},
      {"skipped", {}},
      {"error", {}},
      {"failure", {}},
      {"system-out", {}},
      {"system-err", {}}};
  static const std::map<std::string, std::set<std::string>> kAttributes = {
      {"testsuites", {"name", "tests", "failures", "errors", "disabled", "time"}},
      {"testsuite",
       {"name", "tests", "failures", "errors", "skipped", "disabled", "time", "timestamp",
        "hostname", "id", "package"}},
      {"properties", {}},
      {"property", {"name", "value"}},
      {"testcase", {"name", "classname", "assertions", "time", "status"}},
      {"skipped", {"message"}},
      {"error", {"message", "type"}},
      {"failure", {"message", "type"}},
      {"system-out", {}},
      {"system-err", {}}};
  static const std::map<std::string, std::set<std::string>> kRequired = {
      {"testsuite", {"name", "tests"}},
      {"testcase", {"name", "classname"}},
      {"property", {"name", "value"}}};
  std::vector<std::string> problems;
  if (root.name != "testsuites" && root.name != "testsuite")
    problems.push_back("root element <" + root.name + ">");
  std::vector<const XmlElement*> stack = {&root};
  while (!stack.empty()) {
    const XmlElement* e = stack.back();
    stack.pop_back();
    const auto children = kChildren.find(e->name);
    if (children == kChildren.end()) {
      problems.push_back("unknown element <" + e->name + ">");
      continue;
    }
    for (const auto& [attribute, value] : e->attributes) {
      if (!kAttributes.at(e->name).count(attribute))
        problems.push_back("<" + e->name + "> attribute '" + attribute + "'");
    }
    const auto required = kRequired.find(e->name);
    if (required != kRequired.end()) {
      for (const std::string& r : required->second)
        if (!e->attributes.count(r)) problems.push_back("<" + e->name + "> without '" + r + "'");
    }
    for (const auto& c : e->children) {
      if (!children->second.count(c->name))
        problems.push_back("<" + c->name + "> inside <" + e->name + ">");
      stack.push_back(c.get());
    }
    if (e->name == "testsuites" || e->name == "testsuite") {
      const std::size_t tests = e->all("testcase").size(), failures = e->all("failure").size();
      if (e->attributes.count("tests") && e->attributes.at("tests") != std::to_string(tests))
        problems.push_back("<" + e->name + "> tests=" + e->attributes.at("tests") + " holds " +
                           std::to_string(tests) + " cases");
      if (e->attributes.count("failures") &&
          e->attributes.at("failures") != std::to_string(failures))
        problems.push_back("<" + e->name + "> failures=" + e->attributes.at("failures") +
                           " holds " + std::to_string(failures));
    }
  }
  return problems;
}

}  // namespace ovoid::test
