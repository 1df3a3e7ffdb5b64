#include "orbita/maps/scene_parameter.hpp"

#include <exception>

#include "orbita/core/errors.hpp"

namespace orbita::maps {

double number_parameter(const io::Snapshot& s, const std::string& key) {
  const std::string v = s.parameter(key);
  if (v.empty()) throw InputError("the snapshot's parameters lack " + key);
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    throw InputError("the snapshot's parameter " + key + " = " + v + " is not a number");
  }
}

std::string setup_type(const io::Snapshot& s) {
  std::string v = s.parameter("setup.type");
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

}  // namespace orbita::maps
