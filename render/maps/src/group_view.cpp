#include "orbita/maps/group_view.hpp"

namespace orbita::maps {

ParticleGroupView group_view(const io::ParticleGroup& g, const std::string& kind) {
  ParticleGroupView v;
  v.kind = kind;
  v.count = g.count;
  v.ids = g.ids.size() == g.count && g.count > 0 ? g.ids.data() : nullptr;
  for (const io::Dataset& d : g.fields) {
    if (d.values.size() != g.count * std::size_t(d.components) || d.components < 1 ||
        d.components > 3)
      continue;
    FieldView f;
    f.info = d.info;
    f.components = d.components;
    f.stride = std::size_t(d.components);
    for (int c = 0; c < d.components; ++c) f.data[c] = d.values.data() + c;
    v.fields.push_back(std::move(f));
  }
  return v;
}

}  // namespace orbita::maps
