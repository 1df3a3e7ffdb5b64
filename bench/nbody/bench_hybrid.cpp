// Hybrid (TRACE-style) integrator timings on the scattering scene (scenes/close_encounter.toml):
// steps per second overall, for the steps without any flag (pure Wisdom-Holman map) and for the
// steps with an encounter (IAS15 in the drift) or a close approach to the star (full IAS15), with
// plain WH on the same scene for comparison. A timed driver: bench_nbody's main calls
// bench_hybrid(sink) (the call is one line in bench_nbody.cpp).
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "hybrid/hybrid.hpp"
#include "orbita/core/config.hpp"
#include "orbita/nbody/options.hpp"

namespace orbita::nbody {

namespace {

double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

PointMasses scattering_scene(Options* o) {
  const auto scene =
      std::filesystem::path(__FILE__).parent_path() / "../../scenes/close_encounter.toml";
  Config c = Config::load(scene);
  *o = parse_options(c.root().section("nbody"));
  PointMasses b = read_bodies(c.root(), *o);
  for (auto& r : b.radius) r = 0.0;  // no mergers: the same run every time
  return b;
}

// CPU seconds for `steps` steps of `in` from b; counts the flagged steps if `flagged` is given.
double time_steps(Integrator& in, const PointMasses& b, long steps, long* flagged, double& sink) {
  in.init(b, 0.0);
  auto* h = dynamic_cast<detail::Hybrid*>(&in);
  const double t0 = cpu_now();
  for (long s = 0; s < steps; ++s) {
    in.step();
    if (flagged && h) *flagged += h->last_flags().any();
  }
  const double t = cpu_now() - t0;
  sink += in.synchronised().pos[1].norm();
  return t;
}

}  // namespace

void bench_hybrid(double& sink) {
  Options o;
  const PointMasses b = scattering_scene(&o);
  // The same system with planet c moved out to 1.5 AU (15 mutual Hill radii): no encounter ever.
  PointMasses quiet = b;
  quiet.pos[2] *= 1.5 / 1.06;
  quiet.vel[2] *= std::sqrt(1.06 / 1.5);
  const long steps = static_cast<long>(3000.0 / o.dt);
  Options plain = o;
  plain.integrator = IntegratorKind::wh;
  long flagged = 0, flagged_quiet = 0;
  auto h = make_integrator(o), w = make_integrator(plain);
  const double t_enc = time_steps(*h, b, steps, &flagged, sink);
  const double t_quiet = time_steps(*h, quiet, steps, &flagged_quiet, sink);
  const double t_wh = time_steps(*w, b, steps, nullptr, sink);
  const double t_wh_quiet = time_steps(*w, quiet, steps, nullptr, sink);
  const long redone = dynamic_cast<detail::Hybrid&>(*h).redone_steps();
  std::printf("\nHybrid (TRACE-style), scenes/close_encounter.toml, dt = %g, %ld steps, CPU time\n",
              o.dt, steps);
  std::printf("%-44s %12s %10s %12s\n", "run", "steps/s", "us/step", "flagged");
  const auto row = [&](const char* label, double t, long nflag) {
    std::printf("%-44s %12.0f %10.3f %12ld\n", label, steps / t, 1e6 * t / steps, nflag);
  };
  row("hybrid, scattering scene", t_enc, flagged);
  row("hybrid, no encounters (c at 1.5 AU)", t_quiet, flagged_quiet);
  row("plain WH (democratic), scattering scene", t_wh, 0);
  row("plain WH (democratic), no encounters", t_wh_quiet, 0);
  if (flagged > 0 && flagged_quiet == 0)
    std::printf("cost of a flagged step (IAS15 in the drift): %.2f us; steps redone: %lld\n",
                1e6 * (t_enc - t_quiet) / static_cast<double>(flagged) + 1e6 * t_quiet / steps,
                static_cast<long long>(redone));
}

}  // namespace orbita::nbody
