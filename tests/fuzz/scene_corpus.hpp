#pragma once
// The scene corpus: each shipped scene made small (few particles), then mutated.
#include <filesystem>
#include <string>
#include <vector>

#include "rng.hpp"

namespace orbita_fuzz {

// A shipped scene with its particle count made small, so that `check` (which builds the model)
// costs milliseconds.
std::string small_base(const std::string& scene_name, const std::string& text);

struct Mutant {
  std::string text;
  std::string what;                     // the mutation, for the report
  std::vector<std::string> extra_args;  // --set overrides that are themselves mutations
};

// Mutant number `index` of `base` (the index chooses the kind of mutation, rng the details).
Mutant mutate_scene(const std::string& base, int index, Rng& rng);

}  // namespace orbita_fuzz
