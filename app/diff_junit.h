// What `ovoid diff` shares with `ovoid check --baseline` (diff_cmd.cpp).
#pragma once

#include <string>

#include "anim/report_diff.h"
#include "io/junit.h"
#include "io/options.h"

namespace ovoid::cli {

/// --depth-tolerance D in file units (-1 when not given: each report's contact tolerance); a
/// UsageError naming the option for a bad value.
double read_depth_tolerance(const ArgParser& parser);

/// The JUnit suite of a diff: one case per animation (named FILE, or FILE animation 'NAME' when
/// there are several), failed on a regression, the message naming each new or deeper collision.
JUnitSuite diff_junit(const anim::ReportDiff& diff, const std::string& suite,
                      const std::string& classname, const std::string& file);

}  // namespace ovoid::cli
