#pragma once
// `isph compare CASE`: run a case with both schemes (same resolution, same end time) into
// <out>/compare/isph and <out>/compare/wcsph, then measure and plot both with tools/compare.py into
// <out>/compare/ (docs/compare.md). <out> is out/<case name>, or --out DIR.
#include "app/command_line.hpp"

namespace isph {

/// Returns the exit status; throws like run_simulation on a failed run.
int run_compare(const CommandLine& cl);

}  // namespace isph
