#pragma once
// `orbita compare SCENE [--vary key=v1,v2]... [--out DIR] [--set k=v]... [--threads N]`: the same
// scene run with each variant, then one report (report.html, report.md, report.toml in DIR).
//   1. every variant is loaded and validated (sim::load_scene with its --set list) before any
//      run starts: a bad --vary key or value is an InputError with the scene's own messages;
//      a default variant the scene refuses is a skipped row with the reason;
//   2. the variants run as `orbita run` processes, several at once (runner.hpp);
//   3. the measures are computed from the run directories (measures.hpp) and written.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace orbita::compare {

struct CompareOptions {
  std::filesystem::path scene;
  std::vector<std::string> vary;  // "key=v1,v2"
  bool zip = false;               // the i-th values of every --vary together, not the product
  std::filesystem::path out;      // default: the scene's output.dir + "_compare"
  std::vector<std::string> sets;
  int threads = 0;               // per run; 0 = share the cores
  double timeout = 600;          // seconds of wall time per run before it is stopped; 0 = none
  double relative_timeout = 20;  // x the reference row's wall time (>= 30 s); 0 = none
  std::filesystem::path exe;     // the orbita executable the runs are started with
  std::string command;           // the command line, for the report
  std::FILE* log = stderr;
};

struct CompareResult {
  std::filesystem::path dir;  // where report.html is
  int failed = 0;             // variants that ran and failed, or whose output could not be read
};

CompareResult run_compare(const CompareOptions& o);

}  // namespace orbita::compare
