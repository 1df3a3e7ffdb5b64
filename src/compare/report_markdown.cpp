// DIR/report.md: the report in Markdown, the figures linked beside it.
#include <fmt/format.h>

#include <fstream>

#include "orbita/compare/report.hpp"
#include "orbita/compare/report_text.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::compare {

namespace {

std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

void write_markdown(const Report& r, const std::filesystem::path& path) {
  std::ofstream f(path);
  if (!f) throw FileError("compare: cannot write " + path.string());
  f << "# " << r.title << "\n\n";
  f << "Scene `" << r.scene << "` (" << r.kind << "), "
    << (r.defaults ? "the lecture's default comparisons for this kind of scene"
                   : "the variants given with --vary")
    << ". Command: `" << r.command << "`\n\n";
  f << "## Measures\n\n";
  const auto h = table_header(r);
  f << "|";
  for (const auto& c : h) f << " " << cell(c) << " |";
  f << "\n|";
  for (std::size_t i = 0; i < h.size(); ++i) f << "---|";
  f << "\n";
  for (const Row& row : r.rows) {
    f << "|";
    for (const auto& c : table_cells(r, row)) f << " " << cell(c) << " |";
    f << "\n";
  }
  f << "\n## What the numbers show\n\n";
  for (const Row& row : r.rows)
    f << "* **" << (row.variant.base ? "base" : row.variant.name) << "**: " << row.sentence << "\n";
  f << "\n## How the measures are computed\n\n";
  for (const auto& d : definitions(r)) f << "* " << d << "\n";
  f << "\n## Figures\n\n";
  for (const Figure& fig : r.figures)
    f << "**" << fig.title << "**\n\n![" << fig.title << "](" << fig.file << ")\n\n"
      << fig.caption << "\n\n";
  for (const auto& n : r.notes) f << n << "\n\n";
  const auto slides = compared_slides(r);
  if (!slides.empty()) {
    f << "## Where each choice comes from in the lecture\n\n";
    for (const auto& s : slides)
      f << "### `" << s.key << "`\n\n"
        << s.slide->where << ":\n\n> " << s.slide->quote << "\n\n"
        << s.slide->beyond << "\n\n";
  }
  f << "## Run directories\n\n" << run_directories_note(r) << "\n";
  if (!f) throw FileError("compare: cannot write " + path.string());
}

}  // namespace orbita::compare
