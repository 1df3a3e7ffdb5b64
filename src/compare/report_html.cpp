// DIR/report.html: one self-contained page, the PNG figures embedded as data URIs, no script.
#include <fmt/format.h>

#include <fstream>
#include <iterator>

#include "orbita/compare/report.hpp"
#include "orbita/compare/report_text.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::compare {

namespace {

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// `code` spans of the shared text as <code> elements.
std::string with_code(const std::string& s) {
  std::string out;
  bool open = false;
  for (char c : s) {
    if (c == '`') {
      out += open ? "</code>" : "<code>";
      open = !open;
    } else {
      out += esc(std::string(1, c));
    }
  }
  if (open) out += "</code>";
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 |
                       (unsigned char)bytes[i + 2];
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

std::string data_uri(const std::filesystem::path& png) {
  std::ifstream in(png, std::ios::binary);
  if (!in) throw FileError("compare: cannot read " + png.string());
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "data:image/png;base64," + base64(bytes);
}

void figure(std::ofstream& f, const Figure& fig, const std::filesystem::path& dir, int width) {
  f << "<figure><img src=\"" << data_uri(dir / fig.file) << "\" alt=\"" << esc(fig.title)
    << "\" width=\"" << width << "\"><figcaption><b>" << esc(fig.title) << "</b>. "
    << with_code(fig.caption) << "</figcaption></figure>\n";
}

}  // namespace

void write_html(const Report& r, const std::filesystem::path& path) {
  const auto dir = path.parent_path();
  std::ofstream f(path);
  if (!f) throw FileError("compare: cannot write " + path.string());
  f << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << esc(r.title) << "</title>\n<style>\n"
    << "body { font-family: sans-serif; max-width: 1200px; margin: 1em auto; padding: 0 1em; }\n"
    << "table { border-collapse: collapse; } td, th { border: 1px solid #999; padding: 2px 6px; "
       "text-align: right; } td:first-child { text-align: left; }\n"
    << "figure { display: inline-block; margin: 0.5em; vertical-align: top; }\n"
    << "blockquote { background: #f4f4f4; padding: 0.5em 1em; }\n</style>\n</head>\n<body>\n";
  f << "<h1>" << esc(r.title) << "</h1>\n<p>Scene <code>" << esc(r.scene) << "</code> ("
    << esc(r.kind) << "), "
    << (r.defaults ? "the lecture's default comparisons for this kind of scene"
                   : "the variants given with --vary")
    << ". Command: <code>" << esc(r.command) << "</code></p>\n";
  f << "<h2>Measures</h2>\n<table>\n<tr>";
  for (const auto& c : table_header(r)) f << "<th>" << esc(c) << "</th>";
  f << "</tr>\n";
  for (const Row& row : r.rows) {
    f << "<tr>";
    for (const auto& c : table_cells(r, row)) f << "<td>" << esc(c) << "</td>";
    f << "</tr>\n";
  }
  f << "</table>\n<h2>What the numbers show</h2>\n<ul>\n";
  for (const Row& row : r.rows)
    f << "<li><b>" << esc(row.variant.base ? "base" : row.variant.name)
      << "</b>: " << esc(row.sentence) << "</li>\n";
  f << "</ul>\n<h2>How the measures are computed</h2>\n<ul>\n";
  for (const auto& d : definitions(r)) f << "<li>" << with_code(d) << "</li>\n";
  f << "</ul>\n<h2>Figures</h2>\n";
  for (const Figure& fig : r.figures) {
    if (!fig.side_by_side) f << "<div>\n";
    figure(f, fig, dir, fig.side_by_side ? 360 : 900);
    if (!fig.side_by_side) f << "</div>\n";
  }
  for (const auto& n : r.notes) f << "<p>" << with_code(n) << "</p>\n";
  const auto slides = compared_slides(r);
  if (!slides.empty()) {
    f << "<h2>Where each choice comes from in the lecture</h2>\n";
    for (const auto& s : slides)
      f << "<h3><code>" << esc(s.key) << "</code></h3>\n<p>" << esc(s.slide->where)
        << ":</p>\n<blockquote>" << esc(s.slide->quote) << "</blockquote>\n<p>"
        << esc(s.slide->beyond) << "</p>\n";
  }
  f << "<h2>Run directories</h2>\n<p>" << with_code(run_directories_note(r)) << "</p>\n";
  f << "</body>\n</html>\n";
  if (!f) throw FileError("compare: cannot write " + path.string());
}

}  // namespace orbita::compare
