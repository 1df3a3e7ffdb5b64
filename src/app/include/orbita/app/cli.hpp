#pragma once
// The orbita command line as a function, so that the executable's `main` and in-process test
// drivers (the fuzz harness forks and calls it once per case) run exactly the same code.
namespace orbita::app {

// Parses the arguments, runs the subcommand and returns the exit code: 0 success, 2 bad input
// (scene, option or file), 1 failure during a run, 130 interrupted. Never throws.
int cli_main(int argc, char** argv);

}  // namespace orbita::app
