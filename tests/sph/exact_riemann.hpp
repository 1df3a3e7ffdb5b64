#pragma once
// The exact Riemann solver now lives in the library (orbita/sph/riemann.hpp, shared with the
// renderer's profile plots); these names keep the tests' spelling.
#include "orbita/sph/riemann.hpp"

namespace orbita::sph::test {
using orbita::sph::ExactRiemann;
using orbita::sph::Primitive;
}  // namespace orbita::sph::test
