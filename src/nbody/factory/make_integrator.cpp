// Integrator selection by [nbody] integrator.
#include "hybrid/hybrid.hpp"
#include "ias15/ias15.hpp"
#include "leapfrog/leapfrog.hpp"
#include "orbita/core/errors.hpp"
#include "orbita/nbody/integrator.hpp"
#include "wh/wisdom_holman.hpp"

namespace orbita::nbody {

std::unique_ptr<Integrator> make_integrator(const Options& opts) {
  switch (opts.integrator) {
    case IntegratorKind::wh:
      return std::make_unique<detail::WisdomHolman>(opts);
    case IntegratorKind::leapfrog:
      return std::make_unique<detail::Leapfrog>(opts);
    case IntegratorKind::ias15:
      return std::make_unique<detail::Ias15>(opts);
    case IntegratorKind::hybrid:
      return std::make_unique<detail::Hybrid>(opts);
  }
  throw ConfigError("[nbody]", "integrator", "unknown integrator");
}

}  // namespace orbita::nbody
