#pragma once
// Solver options: the [sph], [eos] and [integrator] tables of a scene.
#include "orbita/core/config.hpp"
#include "orbita/kernels/kind.hpp"
#include "orbita/kernels/self_correction.hpp"
#include "orbita/sph/eos.hpp"

namespace orbita::sph {

// How h is set: lecture's global h = h0/<rho>^(1/d); evolved dh/dt = -h/(d rho) drho/dt;
// adaptive h = eta (m/rho)^(1/d) solved with Newton-Raphson (Price 2012, sec. 2.6).
enum class HMode { global, evolved, adaptive };
// Momentum equation: conservative grad-h form (Price 2012, eq. 35) or the lecture's
// -(1/rho_i) sum_j m_j P_j/rho_j gradW_ij (not momentum conserving).
enum class ForceForm { symmetric, lecture };
enum class ViscositySwitch { none, morris_monaghan, cullen_dehnen };
enum class IntegratorType { leapfrog, euler };

// [integrator]: leapfrog or the lecture's Euler, the step criteria, individual time steps.
struct IntegratorOptions {
  IntegratorType type = IntegratorType::leapfrog;
  double courant = 0.3, force_factor = 0.25;
  // Individual power-of-two time steps (sim/gas_system.hpp): block of length T, particle steps
  // T / 2^bin with bin < max_bins; the limiter keeps a particle's step within a factor
  // 2^bin_difference of its neighbours' (Saitoh & Makino 2009; 2^2 = 4 as in Phantom).
  bool individual_timesteps = false;
  int max_bins = 24;
  int bin_difference = 2;
};

// [sph]: kernel, smoothing length, forces and dissipation; with [eos] and [integrator].
struct SphOptions {
  int dim = 3;
  kernels::KernelKind kernel = kernels::KernelKind::cubic;
  HMode h_mode = HMode::adaptive;
  double eta = 1.2;           // h = eta (m/rho)^(1/d)
  double h0 = 0;              // lecture's global-h constant (0: derived from eta)
  double h_tolerance = 1e-6;  // relative convergence of the Newton-Raphson h iteration
  // Dehnen & Aly (2012) self-contribution correction of the density (kernels/self_correction.hpp):
  // auto = on for the Wendland kernels in 3D, off otherwise.
  kernels::SelfCorrection self_correction = kernels::SelfCorrection::automatic;
  ForceForm force = ForceForm::symmetric;
  bool viscosity = true;
  double alpha = 1.0, alpha_min = 0.0, alpha_max = 1.0, beta = 2.0;
  ViscositySwitch av_switch = ViscositySwitch::none;
  double av_decay = 0.1;  // sigma in tau = h / (sigma c)
  bool conductivity = true;
  double alpha_u = 1.0;
  Eos eos;                       // [eos]
  IntegratorOptions integrator;  // [integrator]
  // Set by the driver when self-gravity uses the grad-h term (adaptive h, kernel softening):
  // the density pass also sums zeta_i/Omega_i (grad_h.hpp) into GasState::zeta, at the h it
  // converges to, over the same neighbours.
  bool gravity_zeta = false;
};

// Reads [sph], [eos] and [integrator] from the scene root.
SphOptions read_options(Section root, int dim);

}  // namespace orbita::sph
