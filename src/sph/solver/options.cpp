#include "orbita/sph/options.hpp"

#include <string>

#include "orbita/kernels/kernels.hpp"

namespace orbita::sph {

namespace {

// [sph]: kernel, smoothing length, force form, artificial viscosity and conductivity.
void read_sph(Section s, SphOptions& o) {
  o.kernel = s.choice<kernels::KernelKind>("kernel", "cubic",
                                           {{"cubic", kernels::KernelKind::cubic},
                                            {"gaussian", kernels::KernelKind::gaussian},
                                            {"quartic", kernels::KernelKind::quartic},
                                            {"quintic", kernels::KernelKind::quintic},
                                            {"wendland_c2", kernels::KernelKind::wendland_c2},
                                            {"wendland_c4", kernels::KernelKind::wendland_c4},
                                            {"wendland_c6", kernels::KernelKind::wendland_c6}});
  o.h_mode = s.choice<HMode>(
      "h_mode", "adaptive",
      {{"adaptive", HMode::adaptive}, {"global", HMode::global}, {"evolved", HMode::evolved}});
  o.eta = s.number("eta", 1.2, Bounds::between(0.5, 3.0));
  o.h0 = s.number("h0", 0.0, Bounds::non_negative());
  o.h_tolerance = s.number("h_tolerance", 1e-6, Bounds{0.0, 1e-2, true, false});
  o.self_correction =
      s.choice<kernels::SelfCorrection>("self_correction", "auto",
                                        {{"auto", kernels::SelfCorrection::automatic},
                                         {"dehnen_aly", kernels::SelfCorrection::dehnen_aly},
                                         {"none", kernels::SelfCorrection::none}});
  // The dimension is the setup's (checked again when the solver is built); the kernel is known.
  if (o.self_correction == kernels::SelfCorrection::dehnen_aly && !kernels::is_wendland(o.kernel))
    s.report("self_correction",
             "\"dehnen_aly\" is fitted for the Wendland kernels only (kernel = \"" +
                 std::string(kernels::kernel_name(o.kernel)) + "\"); use \"auto\" or \"none\"");
  o.force = s.choice<ForceForm>(
      "force", "symmetric", {{"symmetric", ForceForm::symmetric}, {"lecture", ForceForm::lecture}});
  o.viscosity = s.boolean("viscosity", true);
  o.alpha = s.number("alpha", 1.0, Bounds::non_negative());
  o.alpha_min = s.number("alpha_min", 0.0, Bounds::non_negative());
  o.alpha_max = s.number("alpha_max", o.alpha, Bounds::non_negative());
  o.beta = s.number("beta", 2.0, Bounds::non_negative());
  o.av_switch = s.choice<ViscositySwitch>("av_switch", "none",
                                          {{"none", ViscositySwitch::none},
                                           {"morris_monaghan", ViscositySwitch::morris_monaghan},
                                           {"cullen_dehnen", ViscositySwitch::cullen_dehnen}});
  o.av_decay = s.number("av_decay", 0.1, Bounds::positive());
  o.conductivity = s.boolean("conductivity", true);
  o.alpha_u = s.number("alpha_u", 1.0, Bounds::non_negative());
}

// [eos]: the equation of state and the constants its type uses.
Eos read_eos(Section e) {
  Eos eos;
  eos.type = e.choice<EosType>("type", "adiabatic",
                               {{"adiabatic", EosType::adiabatic},
                                {"isothermal", EosType::isothermal},
                                {"polytropic", EosType::polytropic},
                                {"barotropic", EosType::barotropic},
                                {"locally_isothermal", EosType::locally_isothermal}});
  eos.gamma = e.number("gamma", 5.0 / 3.0, Bounds{1.0, std::nullopt, true, false});
  if (eos.type == EosType::polytropic) eos.K = e.number("K", 1.0, Bounds::positive());
  if (eos.type != EosType::adiabatic && eos.type != EosType::polytropic)
    eos.cs = e.number("cs", 1.0, Bounds::positive());
  if (eos.type == EosType::barotropic) eos.rho_crit = e.number("rho_crit", 1.0, Bounds::positive());
  if (eos.type == EosType::locally_isothermal) {
    eos.q = e.number("q", 0.5, Bounds::any());
    eos.r0 = e.number("r0", 1.0, Bounds::positive());
  }
  return eos;
}

// [integrator]: the time integrator, its step criteria and the individual time-step bins.
IntegratorOptions read_integrator(Section in, HMode h_mode) {
  IntegratorOptions o;
  o.type = in.choice<IntegratorType>(
      "type", "leapfrog",
      {{"leapfrog", IntegratorType::leapfrog}, {"euler", IntegratorType::euler}});
  o.courant = in.number("courant", 0.3, Bounds{0.0, 1.0, true, false});
  o.force_factor = in.number("force_factor", 0.25, Bounds{0.0, 1.0, true, false});
  o.individual_timesteps = in.boolean("individual_timesteps", false);
  if (o.individual_timesteps) {
    o.max_bins = static_cast<int>(in.integer("max_bins", 24, Bounds::between(1, 40)));
    o.bin_difference = static_cast<int>(in.integer("bin_difference", 2, Bounds::between(1, 8)));
    if (o.type != IntegratorType::leapfrog)
      in.report("individual_timesteps", "individual time steps need type = \"leapfrog\"");
    else if (h_mode == HMode::global)
      in.report("individual_timesteps",
                "individual time steps need a per-particle h ([sph] h_mode adaptive or evolved)");
    if (in.has_problems()) o.individual_timesteps = false;
  }
  return o;
}

}  // namespace

SphOptions read_options(Section root, int dim) {
  SphOptions o;
  o.dim = dim;
  read_sph(root.section("sph"), o);
  o.eos = read_eos(root.section("eos"));
  o.integrator = read_integrator(root.section("integrator"), o.h_mode);
  return o;
}

}  // namespace orbita::sph
