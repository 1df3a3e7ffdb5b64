#pragma once
// Where each compared choice comes from in the lecture (Parte 6 of "Métodos Numéricos y
// Simulaciones en Astrofísica": Integradores Simplécticos y Smoothed Particle Hydrodynamics), with
// its formula quoted in the lecture's notation, and what Orbita has beyond it.
#include <string>

namespace orbita::compare {

struct LectureSlide {
  std::string where;   // "Parte 6, Smoothed Particle Hydrodynamics, slide 11 of 13"
  std::string quote;   // the lecture's words and formulas (Spanish, as on the slide)
  std::string beyond;  // the values that are not the lecture's, and where they come from
};

// The slide for a compared key ("sph.h_mode", "nbody.integrator", ...); nullptr for keys the
// lecture does not discuss.
const LectureSlide* lecture_slide(const std::string& key);

}  // namespace orbita::compare
