// ovoid classify [--method M] [--json PATH] FILE.csv — one word per pair on stdout.
#include <array>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/commands.h"
#include "core/classify.h"
#include "core/classify_batch.h"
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
  const bool want_json = parser.has("--json");
  if (want_json && parser.value("--json").empty()) throw option_error("--json", "empty path");

  // Each row is classified as it is read, in blocks (so that the time measured is the
  // classifier's), and only its answer is kept: a byte for the relation and one for the decider,
  // plus its line for --json. Nothing is printed before the whole file has been read and validated.
  // The certified method runs on the block through classify_batch (core/classify_batch.h: the
  // scalar classify's relations, pair by pair, its cheap levels in SIMD).
  std::array<long, 3> counts{};
  std::array<long, kDeciderCount> deciders{};
  std::vector<uint8_t> relations, decided_by;
  std::vector<int> lines;
  std::vector<PairRow> batch;
  std::vector<ClassifyResult> results;
  constexpr size_t kBatch = 4096;
  batch.reserve(kBatch);
  double ms = 0;
  auto classify_block = [&] {
    if (batch.empty()) return;
    const auto start = std::chrono::steady_clock::now();
    if (*method == Method::Certified) {
      results.resize(batch.size());
      classify_batch_strided(&batch[0].a, &batch[0].b, sizeof(PairRow), batch.size(),
                             results.data());
    }
    for (size_t i = 0; i < batch.size(); ++i) {
      Relation relation;
      if (*method == Method::Certified) {
        const ClassifyResult& r = results[i];
        relation = r.relation;
        ++deciders[static_cast<int>(r.decided_by)];
        if (want_json) decided_by.push_back(static_cast<uint8_t>(r.decided_by));
      } else {
        relation = classify_with(*method, batch[i].a, batch[i].b);
      }
      ++counts[static_cast<int>(relation)];
      relations.push_back(static_cast<uint8_t>(relation));
      if (want_json) lines.push_back(batch[i].line);
    }
    ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    batch.clear();
  };
  for_each_pair_row(path, [&](const PairRow& row) {
    batch.push_back(row);
    if (batch.size() == kBatch) classify_block();
  });
  classify_block();
  // The outputs are opened once the input is known good and before anything is printed.
  OutputFile json(parser.value("--json"));

  if (!json.to_stdout()) {
    std::string words;
    for (size_t i = 0; i < relations.size(); ++i) {
      words += to_string(static_cast<Relation>(relations[i]));
      words += '\n';
      if (words.size() >= (size_t{1} << 16) || i + 1 == relations.size()) {
        std::cout << words;
        words.clear();
      }
    }
    std::cout << std::flush;
  }
  std::cerr << "ovoid classify: " << relations.size() << " pairs from " << path << " ("
            << method_name << "): " << counts[0] << " separated, " << counts[1] << " touching, "
            << counts[2] << " overlapping";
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
    // The document as nlohmann::json's dump(2) writes it, its "pairs" array written here row by
    // row (a json object per row held 1.25 KB a row: 2.5 GB for two million rows).
    const nlohmann::json doc = {
        {"version", 1},
        {"command", "classify"},
        {"file", path},
        {"method", method_name},
        {"pairs", nlohmann::json::array()},
        {"counts", {{"separated", counts[0]}, {"touching", counts[1]}, {"overlapping", counts[2]}}},
        {"milliseconds", ms}};
    const std::string text = doc.dump(2);
    const std::string empty_pairs = "\"pairs\": []";
    const size_t at = text.find(empty_pairs);
    std::string out = text.substr(0, at) + "\"pairs\": [";
    for (size_t i = 0; i < relations.size(); ++i) {
      out += i ? ",\n    {\n" : "\n    {\n";
      if (*method == Method::Certified) {
        out += "      \"decided_by\": \"";
        out += to_string(static_cast<Decider>(decided_by[i]));
        out += "\",\n";
      }
      out += "      \"line\": " + std::to_string(lines[i]) + ",\n      \"relation\": \"";
      out += to_string(static_cast<Relation>(relations[i]));
      out += "\"\n    }";
      if (out.size() >= (size_t{1} << 20)) {
        json.write(out);
        out.clear();
      }
    }
    out += relations.empty() ? "]" : "\n  ]";
    out += text.substr(at + empty_pairs.size()) + "\n";
    json.write(out);
  }
  return 0;
}

}  // namespace ovoid::cli
