// ovoid classify [--method M] [--json PATH] FILE.csv — one word per pair on stdout.
#include <array>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/commands.h"
#include "core/classify.h"
#include "io/options.h"
#include "io/output.h"
#include "io/pairs_csv.h"

namespace ovoid::cli {

int run_classify(const Args& args) {
  ArgParser parser(
      "classify", "[--method M] [--json PATH] FILE.csv",
      "Classifies each ellipsoid pair of FILE.csv (header " + pairs_csv_header() +
          "; '-' reads standard input) and prints one word per row on stdout:\n"
          "separated, touching or overlapping. The whole file is validated first;\n"
          "a bad row is an error naming its line and field (exit 2, nothing printed).");
  parser.option(
      "--method", "M",
      "certified (default, never wrong), cofactor-sturm, cofactor-descartes,\n"
      "                         rearranged-sturm, rearranged-descartes, contact-function");
  parser.option("--json", "PATH", "also write the results as JSON ('-' for stdout)");
  parser.positional("FILE.csv", 1, 1);
  if (!parser.parse(args, std::cout)) return 0;

  const std::string method_name = parser.value("--method", "certified");
  const std::optional<Method> method = parse_method(method_name);
  if (!method)
    throw option_error("--method",
                       "unknown method '" + method_name + "' (see 'ovoid classify --help')");
  const std::string path = parser.positionals().front();
  const std::vector<PairRow> rows = read_pairs_csv(path);
  // The outputs are opened once the input is known good and before anything is printed.
  if (parser.has("--json") && parser.value("--json").empty())
    throw option_error("--json", "empty path");
  OutputFile json(parser.value("--json"));

  std::array<int, 3> counts{};
  std::array<int, kDeciderCount> deciders{};
  nlohmann::json results = nlohmann::json::array();
  std::ostringstream words;
  const auto start = std::chrono::steady_clock::now();
  for (const PairRow& row : rows) {
    Relation relation;
    nlohmann::json entry = {{"line", row.line}};
    if (*method == Method::Certified) {
      const ClassifyResult r = classify(row.a, row.b);
      relation = r.relation;
      ++deciders[static_cast<int>(r.decided_by)];
      entry["decided_by"] = to_string(r.decided_by);
    } else {
      relation = classify_with(*method, row.a, row.b);
    }
    ++counts[static_cast<int>(relation)];
    entry["relation"] = to_string(relation);
    results.push_back(entry);
    words << to_string(relation) << '\n';
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  if (!json.to_stdout()) std::cout << words.str() << std::flush;
  std::cerr << "ovoid classify: " << rows.size() << " pairs from " << path << " (" << method_name
            << "): " << counts[0] << " separated, " << counts[1] << " touching, " << counts[2]
            << " overlapping";
  if (*method == Method::Certified) {
    std::cerr << "; decided by";
    const char* sep = " ";
    for (int i = 0; i < kDeciderCount; ++i) {
      if (deciders[i] == 0) continue;
      std::cerr << sep << to_string(static_cast<Decider>(i)) << ' ' << deciders[i];
      sep = ", ";
    }
  }
  std::cerr << "; " << ms << " ms\n";

  if (json.enabled()) {
    nlohmann::json doc = {
        {"version", 1},
        {"command", "classify"},
        {"file", path},
        {"method", method_name},
        {"pairs", results},
        {"counts", {{"separated", counts[0]}, {"touching", counts[1]}, {"overlapping", counts[2]}}},
        {"milliseconds", ms}};
    json.write(doc.dump(2) + "\n");
  }
  return 0;
}

}  // namespace ovoid::cli
