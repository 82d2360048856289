// ovoid demo [--out DIR] — the built-in demonstration.
//
// For now (the core issue): classifies the shipped sample of pairs (assets/pairs/demo_pairs.csv,
// made by assets/pairs/make_demo_pairs.cpp) with the certified classifier and with each thesis
// variant, prints the certified words on stdout and a comparison on stderr, writes DIR/classify.txt
// and DIR/classify.json, and exits 0 when the certified answers are the expected ones
// (assets/pairs/demo_pairs.expected, labelled by the exact oracle), 1 otherwise.
#include <array>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli.h"
#include "app/commands.h"
#include "app/pairs_csv.h"
#include "core/classify.h"
#include "core/error.h"

namespace ovoid::cli {
namespace {

std::vector<std::string> read_words(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::vector<std::string> words;
  std::string word;
  while (in >> word) words.push_back(word);
  return words;
}

}  // namespace

int run_demo(const Args& args) {
  ArgParser parser(
      "demo", "[--out DIR]",
      "Runs the built-in demonstration: classifies the shipped sample of ellipsoid pairs\n"
      "(near-tangent, touching, nested, needle-thin, far from the origin) with the certified\n"
      "test and the thesis's four plain-double variants, and compares them with the exact\n"
      "answers. Exit 0 when the certified answers are the expected ones.");
  parser.option("--out", "DIR", "where to write the results (default output/demo)");
  if (!parser.parse(args, std::cout)) return 0;
  const std::string out_dir = parser.value("--out", "output/demo");

  const std::string pairs_path = assets_dir() + "/pairs/demo_pairs.csv";
  const std::vector<PairRow> rows = read_pairs_csv(pairs_path);
  const std::vector<std::string> expected = read_words(assets_dir() + "/pairs/demo_pairs.expected");
  if (expected.size() != rows.size()) {
    throw InputError(pairs_path + ": " + std::to_string(rows.size()) + " pairs but " +
                     std::to_string(expected.size()) + " expected labels");
  }

  std::array<int, kMethodCount> wrong{};
  std::ostringstream words;
  nlohmann::json pairs = nlohmann::json::array();
  for (size_t i = 0; i < rows.size(); ++i) {
    const ClassifyResult certified = classify(rows[i].a, rows[i].b);
    nlohmann::json entry = {{"line", rows[i].line},
                            {"expected", expected[i]},
                            {"decided_by", to_string(certified.decided_by)}};
    for (int m = 0; m < kMethodCount; ++m) {
      const Relation r =
          m == 0 ? certified.relation : classify_with(static_cast<Method>(m), rows[i].a, rows[i].b);
      entry[to_string(static_cast<Method>(m))] = to_string(r);
      if (expected[i] != to_string(r)) ++wrong[m];
    }
    pairs.push_back(entry);
    words << to_string(certified.relation) << '\n';
  }
  std::cout << words.str() << std::flush;
  write_text(out_dir + "/classify.txt", words.str());
  nlohmann::json doc = {{"version", 1}, {"command", "demo"}, {"pairs", pairs}};
  write_text(out_dir + "/classify.json", doc.dump(2) + "\n");

  std::cerr << "ovoid demo: " << rows.size() << " pairs from " << pairs_path << "\n";
  for (int m = 0; m < kMethodCount; ++m) {
    std::string name = to_string(static_cast<Method>(m));
    name.resize(22, ' ');
    std::cerr << "  " << name << (rows.size() - wrong[m]) << " of " << rows.size() << " right\n";
  }
  std::cerr << "  results in " << out_dir << "/classify.txt and classify.json\n";
  if (wrong[0] != 0) {
    std::cerr << "ovoid demo: the certified answers differ from the expected ones\n";
    return 1;
  }
  return 0;
}

}  // namespace ovoid::cli
