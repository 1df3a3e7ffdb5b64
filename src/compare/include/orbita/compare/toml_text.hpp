#pragma once
// TOML literals for the small files orbita compare writes (compare_run.toml, report.toml).
#include <string>

namespace orbita::compare {

std::string toml_string(const std::string& s);  // basic string, escaped
std::string toml_number(double v);              // 17 significant digits; nan, inf as TOML has them

}  // namespace orbita::compare
