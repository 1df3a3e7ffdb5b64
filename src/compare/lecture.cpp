#include "orbita/compare/lecture.hpp"

#include <map>

namespace orbita::compare {

// Slides are counted by their headings in the lecture text: 1 title, 2-6 Integradores
// Simplécticos, 7-13 Smoothed Particle Hydrodynamics.
const LectureSlide* lecture_slide(const std::string& key) {
  static const std::map<std::string, LectureSlide> slides = {
      {"integrator.type",
       {"Parte 6, Smoothed Particle Hydrodynamics, slides 7 and 13 of 13",
        "dr_i/dt = v_i,  dv_i/dt = -(1/rho_i) nabla P_i - nabla Phi_i; \"Un código SPH simple debe "
        "incluir: [...] un esquema de integración numérica para avanzar posición y velocidad "
        "(Euler!).\"",
        "euler is the lecture's forward Euler; leapfrog (kick-drift-kick, symplectic and "
        "time-reversible) is beyond the lecture."}},
      {"sph.force",
       {"Parte 6, Smoothed Particle Hydrodynamics, slides 7 and 12 of 13",
        "dv_i/dt = -(1/rho_i) nabla P_i - nabla Phi_i,  nabla P(r) = sum_{j=1}^N m_j (P_j/rho_j) "
        "nabla W(|r - r_j|, h)",
        "lecture is that form; symmetric is the pairwise-antisymmetric form -sum_j m_j "
        "(P_i/(Omega_i rho_i^2) nabla W_ij(h_i) + P_j/(Omega_j rho_j^2) nabla W_ij(h_j)) (Price "
        "2012, eqs. 35, 37), which conserves momentum to rounding."}},
      {"sph.h_mode",
       {"Parte 6, Smoothed Particle Hydrodynamics, slide 11 of 13",
        "h = h_0/<rho>^{1/3},  <rho> = (1/N) sum_{i=1}^N rho_i; \"pero se puede tomar variable, "
        "por ejemplo dependiendo de cambios de densidad\": dh_i/dt = -(h_i/(3 rho_i)) drho_i/dt",
        "global is the first formula, evolved the second; adaptive (h_i = eta (m_i/rho_i)^{1/d} "
        "solved together with rho_i, grad-h terms) is beyond the lecture."}},
      {"sph.kernel",
       {"Parte 6, Smoothed Particle Hydrodynamics, slide 9 of 13",
        "W(|r - r_j|; h) = 1/(h^3 pi^{3/2}) exp[-(|r - r_j|/h)^2]; W(r, h) = 1/(pi h^3) [1 - "
        "(3/2)(r/h)^2 + (3/4)(r/h)^3] for 0 <= r/h <= 1, 1/(4 pi h^3) [2 - (r/h)]^3 for 1 <= r/h "
        "<= 2, 0 for r/h >= 2",
        "gaussian and cubic are the lecture's kernels; wendland_c4 (Wendland 1995, Dehnen & Aly "
        "2012: no pairing instability) is beyond the lecture."}},
      {"nbody.integrator",
       {"Parte 6, Integradores Simplécticos, slides 3 and 6 of 13",
        "H = H_{Kepler} + H_{interaction}; \"Si el paso de integración es fijo se conserva la "
        "energía (H). Entonces, no se puede usar para calcular acercamientos. Usualmente se toman "
        "3 R_H, donde R_H = a_i (m_i/m_0)^{1/3}.\"",
        "wh is the fixed-step Wisdom-Holman map; hybrid switches each pair closer than "
        "encounter_hill_radii (3) Hill radii to IAS15 inside the drift (TRACE, Lu, Hernandez & "
        "Rein 2024)."}},
      {"nbody.coordinates",
       {"Parte 6, Integradores Simplécticos, slide 6 of 13",
        "\"Como H viene expresado considerando un centro fijo, si hay más de dos partículas hay "
        "que utilizar coordenadas jacobianas para corregir (p_i están referidas al centro de masa "
        "pero las r_{i,j} no).\"",
        "jacobi is the lecture's choice; democratic_heliocentric (Duncan, Levison & Lee 1998) "
        "splits H differently and is the hybrid's."}},
      {"nbody.corrector",
       {"Parte 6, Integradores Simplécticos, slide 5 of 13 (the map that the corrector wraps)",
        "Delta v'_i = Delta t (dv'_i/dt)_{interaction},  (dv'_i/dt)_{interaction} = (1/m'_i) (- "
        "partial H_{interaction} / partial r'_i)",
        "Symplectic correctors (Wisdom, Holman & Touma 1996) are not in the lecture: they remove "
        "the map's O(epsilon dt^2) energy error at the cost of a few extra kicks and drifts "
        "before and after the output."}},
      {"nbody.integrator=ias15",
       {"Parte 6, Integradores Simplécticos, slides 3 and 4 of 13 (what WH exploits)",
        "H = H_{Kepler} + H_{interaction}; r(t) = f(t, t_0) r(t_0) + g(t, t_0) v(t_0)",
        "IAS15 (Rein & Spiegel 2015), a 15th-order adaptive non-symplectic integrator, is not in "
        "the lecture: it is the reference without splitting error."}},
  };
  const auto it = slides.find(key);
  return it == slides.end() ? nullptr : &it->second;
}

}  // namespace orbita::compare
