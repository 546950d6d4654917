// The hot paths as they were before they were made fast, kept selectable so that benchmarks
// print the ratio against them in one run (tools/benchmark.sh). Both give the same results;
// tests check that they do.
#pragma once

namespace game {

/// Process-wide: set once before runs start (the CLI's --previous-implementation), read when a
/// brain or a simulation is made.
void UsePreviousImplementation(bool on);
bool PreviousImplementation();

}  // namespace game
