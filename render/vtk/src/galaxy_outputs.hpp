#pragma once
// The pictures of galaxy runs (snapshots with dark matter or collisionless stars), beside the
// others of `orbita render`:
//   galaxy_COMPONENT_NNNN.png   surface density of gas, stars, dark_matter: face-on (x-y) and
//                               edge-on (x-z) panels, each with its colour bar
//   galaxy_composite_NNNN.png   gas (nebula) with the stars (stellar) blended over it, face-on
//                               and edge-on (when the run has gas or stars)
//   rotation_curve_NNNN.png     v_c(R) per component and total, analytic curves dashed (km/s
//                               in physical unit systems)
// The view (centre and size) and each component's colour scale are fixed by the first snapshot
// holding the component, so the frames of a movie share them.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/galaxy_maps.hpp"
#include "orbita/maps/rotation_curve.hpp"
#include "orbita/render/frames.hpp"

namespace orbita::render::detail {

class GalaxyOutputs {
 public:
  // Panels of resolution x resolution pixels; `analytic` may be empty.
  GalaxyOutputs(const std::filesystem::path& dir, int resolution,
                maps::AnalyticRotationProvider analytic);
  // The pictures of one snapshot, appended to `written`.
  void draw(const io::Snapshot& s, const std::string& label,
            std::vector<std::filesystem::path>& written);
  // The frames of the galaxy movie, in order: the composites (dark-matter frames when there
  // are none).
  const std::vector<std::filesystem::path>& movie_frames() const {
    return composites_.empty() ? fallback_ : composites_;
  }

 private:
  void save(const maps::RgbImage& img, const std::string& name,
            std::vector<std::filesystem::path>& written, std::vector<std::filesystem::path>* movie);
  maps::RgbImage component_frame(const maps::ComponentMaps& m, const io::Snapshot& s);
  maps::RgbImage composite_frame(const std::vector<maps::ComponentMaps>& maps,
                                 const io::Snapshot& s);
  maps::RgbImage rotation_plot(const io::Snapshot& s);
  FrameInfo info(const io::Snapshot& s, bool face_on, const std::string& caption) const;

  std::filesystem::path dir_;
  int resolution_;
  maps::AnalyticRotationProvider analytic_;
  std::optional<maps::GalaxyView> view_;
  std::optional<maps::ProjectedKernel> kernel_;
  std::map<maps::Component, maps::PanelScales> scales_;
  FrameRenderer panel_, square_, plots_;
  std::vector<std::filesystem::path> composites_, fallback_;
};

}  // namespace orbita::render::detail
