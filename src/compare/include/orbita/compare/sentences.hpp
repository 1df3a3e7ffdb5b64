#pragma once
// The sentence under each row of the report, generated from the numbers only: the row's energy
// error against its reference row's as a ratio, the analytic error and the cost likewise.
#include <string>
#include <vector>

#include "orbita/compare/report.hpp"

namespace orbita::compare {

// "a is 120x b" / "a is 1/3.2 of b" for two non-negative numbers.
std::string ratio_phrase(double a, double b);

// Fills Row::sentence of every row (references looked up by name).
void write_sentences(std::vector<Row>& rows);

}  // namespace orbita::compare
