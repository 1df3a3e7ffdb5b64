#include "orbita/sph/hydro.hpp"

namespace orbita::sph {

std::unique_ptr<Hydro> make_hydro_cubic(const SphOptions&, const Box&);
std::unique_ptr<Hydro> make_hydro_gaussian(const SphOptions&, const Box&);
std::unique_ptr<Hydro> make_hydro_quartic(const SphOptions&, const Box&);
std::unique_ptr<Hydro> make_hydro_quintic(const SphOptions&, const Box&);
std::unique_ptr<Hydro> make_hydro_wendland_c2(const SphOptions&, const Box&);
std::unique_ptr<Hydro> make_hydro_wendland_c4(const SphOptions&, const Box&);
std::unique_ptr<Hydro> make_hydro_wendland_c6(const SphOptions&, const Box&);

std::unique_ptr<Hydro> make_hydro(const SphOptions& o, const Box& b) {
  switch (o.kernel) {
    case kernels::KernelKind::cubic:
      return make_hydro_cubic(o, b);
    case kernels::KernelKind::gaussian:
      return make_hydro_gaussian(o, b);
    case kernels::KernelKind::quartic:
      return make_hydro_quartic(o, b);
    case kernels::KernelKind::quintic:
      return make_hydro_quintic(o, b);
    case kernels::KernelKind::wendland_c2:
      return make_hydro_wendland_c2(o, b);
    case kernels::KernelKind::wendland_c4:
      return make_hydro_wendland_c4(o, b);
    case kernels::KernelKind::wendland_c6:
      break;
  }
  return make_hydro_wendland_c6(o, b);
}

}  // namespace orbita::sph
