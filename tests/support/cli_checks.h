// Catch2 checks on runs of the real `ovoid` binary, shared by the CLI tests (tests/cli/).
#pragma once

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "tests/support/cli_run.h"

namespace ovoid::test {

/// `arguments` run in `dir` under the hostile-input limits (CliDir::run_capped) fail cleanly:
/// exit 2, nothing on stdout, every `wanted` piece in the message.
inline void fails(const CliDir& dir, const std::string& arguments,
                  const std::vector<std::string>& wanted) {
  const Run r = dir.run_capped(arguments);
  CAPTURE(arguments, r.err, r.exit_code);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  for (const std::string& w : wanted) CHECK(r.err.find(w) != std::string::npos);
}

}  // namespace ovoid::test
