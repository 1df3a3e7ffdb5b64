#pragma once
// Linear theory of the shear layer, the reference of the Kelvin-Helmholtz setup
// (src/sph/setups/vortices.cpp). Medium 1 (density rho1, x-velocity v1) below, medium 2
// above, uniform pressure P, ideal gas gamma; smoothing = 0: a vortex sheet, L > 0: the kh_ramp
// profile of width L between them.
#include <complex>

namespace orbita::analysis {

struct ShearLayer {
  double rho1 = 1.0, v1 = -0.5, rho2 = 2.0, v2 = 0.5, pressure = 2.5, gamma = 5.0 / 3.0;
  double smoothing = 0.0;
};
// Complex frequency omega (Im > 0: e-folding rate) of the most unstable mode exp(i(kx - omega t))
// of wavenumber k: sharp sheet, the compressible dispersion relation (Miles 1958; Landau &
// Lifshitz sec. 84); smooth layer, the linearised compressible Euler equations integrated across
// the layer and matched to the decaying far-field solutions (shooting). Throws RunError if no
// growing mode is found.
std::complex<double> shear_layer_frequency(const ShearLayer& s, double k);

}  // namespace orbita::analysis
