#pragma once
// The comparison report: its rows and figures, written as DIR/report.html (self-contained: the
// PNGs embedded as data URIs, no JavaScript), DIR/report.md (the PNGs linked) and DIR/report.toml
// (the table, machine-readable: what the tests check).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "orbita/compare/measures.hpp"
#include "orbita/compare/runner.hpp"
#include "orbita/compare/variants.hpp"

namespace orbita::compare {

struct Row {
  Variant variant;
  RunOutcome run;
  std::optional<Measures> measures;  // absent when skipped, failed, or unreadable
  std::string problem;               // why there are no measures
  std::string sentence;              // what the numbers show (sentences.hpp)
};

struct Figure {
  std::string title;
  std::string file;  // PNG, relative to the report's directory
  std::string caption;
  bool side_by_side = false;  // one of a row of maps
};

struct Report {
  std::string scene, title, command;
  std::string kind;  // "gas" or "N-body"
  bool defaults = false;
  std::vector<Row> rows;
  std::vector<std::string> varied_keys;  // the --vary keys (the lecture slides of each)
  std::vector<Figure> figures;
  std::vector<std::string> notes;  // said under the figures (e.g. pictures need the render module)
  std::string solution_note;       // the analytic solution used, or why there is none
  int at_once = 1, threads_each = 1;  // how the runs shared the machine
};

void write_markdown(const Report& r, const std::filesystem::path& path);
void write_html(const Report& r, const std::filesystem::path& dir_and_path);
void write_toml(const Report& r, const std::filesystem::path& path);

// Table cells shared by the writers: "3.10e-02", "—" for a missing value.
std::string sci(double v);
std::string row_status(const Row& r);

}  // namespace orbita::compare
