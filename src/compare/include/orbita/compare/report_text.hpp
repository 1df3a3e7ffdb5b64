#pragma once
// The words of the report that the HTML and Markdown writers share: column headings, cells, the
// definitions of the measures and the lecture sections of the compared keys.
#include <string>
#include <vector>

#include "orbita/compare/lecture.hpp"
#include "orbita/compare/report.hpp"

namespace orbita::compare {

std::vector<std::string> table_header(const Report& r);
std::vector<std::string> table_cells(const Report& r, const Row& row);

// One paragraph per measure: how it is computed.
std::vector<std::string> definitions(const Report& r);

// The compared keys with their lecture slides (keys the lecture does not discuss are left out).
struct KeySlide {
  std::string key;
  const LectureSlide* slide;
};
std::vector<KeySlide> compared_slides(const Report& r);

// The closing paragraph: the run directories are ordinary `orbita run` directories.
std::string run_directories_note(const Report& r);

}  // namespace orbita::compare
