#pragma once
// The maps of a galaxy picture: surface density of each component (gas with its own
// SmoothingLength, stars and dark matter with k-nearest-neighbour smoothing lengths) face-on
// (looking down z at the x-y plane) and edge-on (looking along y at the x-z plane), on one square
// view centred on the galaxy (galaxy_centre.hpp), with colour scales fixed over a run.
#include <vector>

#include "orbita/io/snapshot.hpp"
#include "orbita/maps/colour_scale.hpp"
#include "orbita/maps/galaxy_centre.hpp"
#include "orbita/maps/knn_smoothing.hpp"
#include "orbita/maps/map2d.hpp"
#include "orbita/maps/plane_spec.hpp"
#include "orbita/maps/projected_kernel.hpp"

namespace orbita::maps {

struct GalaxyView {
  GalaxyCentre centre;
  double half_width = 1;                    // the square's half side (code length)
  PlaneSpec face_on(int resolution) const;  // x-y about the centre
  PlaneSpec edge_on(int resolution) const;  // x-z about the centre
};

// The view of a snapshot: centred on galaxy_centre(s), half side 1.3 x the radius holding 90 %
// of the stellar mass about it (without stars: 2 x the half-mass radius of the dark matter, or of
// the gas).
GalaxyView galaxy_view(const io::Snapshot& s);

struct ComponentMaps {
  Component component = Component::stars;
  Map2D face_on, edge_on;  // surface density [M L^-2]
};

// One entry per component with particles (galaxy_components), in the order gas, stars, dark
// matter. `neighbours` is the k of the collisionless smoothing lengths.
std::vector<ComponentMaps> galaxy_maps(const io::Snapshot& s, const GalaxyView& view,
                                       int resolution, const ProjectedKernel& kernel,
                                       int neighbours = kDefaultNeighbours);

// Logarithmic scales for a component's panels over a run, face-on and edge-on apart (the edge-on
// columns of a disc are many times the face-on ones): [lo, max], max the panel's largest pixel and
// lo half its 1 % quantile of the positive pixels (the faintest parts just above black), but no
// less than max / 10^decades, `decades` 4 for the collisionless components and 3.5 for gas.
struct PanelScales {
  ColourScale face_on, edge_on;
};
PanelScales component_scales(const ComponentMaps& m);

}  // namespace orbita::maps
