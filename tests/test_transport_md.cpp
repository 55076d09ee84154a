// Dense-fluid transport by MD: Green–Kubo against SLLOD, VACF against MSD, Enskog theory.
#include <ktc/dense/enskog.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/heat_flow.hpp>
#include <ktc/md/lammps/lammps.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/sph/scaling.hpp>
#include <ktc/md/sllod.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace ktc;

TEST_CASE("green-kubo eta equals sllod eta at zero rate, Lucy 2D at rho = 4, kT = 1", "[green_kubo][sllod][long]") {
  // Two independent methods on the same state (N = 256). Both errors are statistical (≈ 10 %);
  // the claim: a few times the dilute 1.328.
  const Potential p = parse_potential("lucy:dim=2");
  GreenKuboOptions g;
  g.state.particles = 256, g.state.steps = 24000, g.state.equilibration = 1000;
  g.runs = 2, g.blocks = 6, g.t_max = 3, g.threads = 2, g.diffusion = false;
  const GreenKuboResult gk = green_kubo(p, g);
  std::vector<SllodResult> runs;
  for (double rate : {0.1, 0.2, 0.4}) {
    SllodOptions s;
    s.state.particles = 256, s.state.steps = 16000, s.state.equilibration = 1000, s.rate = rate;
    runs.push_back(sllod_shear(p, s));
    CHECK(runs.back().run.momentum < 1e-10);
    CHECK(runs.back().run.temperature == Approx(1).epsilon(1e-10));
  }
  const ZeroRateFitResult f = zero_rate_viscosity(runs);
  INFO("GK " << gk.eta.value << " ± " << gk.eta.error << " (t_cut " << gk.eta.t_cut << "), SLLOD " << f.eta0 << " ± " << f.eta0_error);
  CHECK(gk.eta.error < 0.25 * gk.eta.value);
  CHECK(std::abs(gk.eta.value - f.eta0) < 3 * std::hypot(gk.eta.error, f.eta0_error));
  CHECK(f.eta0 > 2 * 1.328);
  CHECK(gk.run.energy_drift < 1e-3);
}

TEST_CASE("green-kubo: D from the VACF equals D from the mean-square displacement", "[green_kubo]") {
  const Potential p = parse_potential("lucy:dim=2");
  GreenKuboOptions g;
  g.state.particles = 256, g.state.steps = 12000, g.state.equilibration = 500;
  g.runs = 2, g.blocks = 4, g.t_max = 6, g.t_cut = 6, g.threads = 2;
  const GreenKuboResult r = green_kubo(p, g);
  INFO("VACF " << r.D.value << " ± " << r.D.error << ", MSD " << r.D_msd.value << " ± " << r.D_msd.error);
  CHECK(std::abs(r.D.value - r.D_msd.value) < 4 * std::hypot(r.D.error, r.D_msd.error));
  CHECK(r.D.error < 0.05 * r.D.value);
  CHECK(std::isnan(r.D_inf));  // no Yeh–Hummer D∞ in 2D
  CHECK(std::isnan(r.D_inf_error));
}

TEST_CASE("green-kubo and sllod refuse bad input", "[green_kubo][sllod]") {
  const Potential p = parse_potential("lucy:dim=2");
  GreenKuboOptions g;
  g.t_max = 1e6;
  CHECK_THROWS_AS(green_kubo(p, g), InvalidArgument);
  g = GreenKuboOptions{};
  g.runs = 1, g.blocks = 1;
  CHECK_THROWS_AS(green_kubo(p, g), InvalidArgument);
  g = GreenKuboOptions{};
  g.state.temperature = -1;
  CHECK_THROWS_AS(green_kubo(p, g), InvalidArgument);
  CHECK_THROWS_AS(green_kubo(parse_potential("lj"), GreenKuboOptions{}), InvalidArgument);
  SllodOptions s;
  s.rate = std::nan("");
  CHECK_THROWS_AS(sllod_shear(p, s), InvalidArgument);
  CHECK_THROWS_AS(zero_rate_viscosity({}), InvalidArgument);
}

TEST_CASE("md refuses what it cannot run: a rate or a step too small to act, runs beyond the memory", "[green_kubo][sllod][faults]") {
  const Potential p = parse_potential("lucy:dim=2");
  SllodOptions s;
  s.state.particles = 64, s.state.steps = 2000, s.state.equilibration = 200;
  s.rate = 1e-300;  // issue 31 (a): eta = -2.6e299 +- 5.7e298, status ok
  CHECK_THROWS_WITH(sllod_shear(p, s), Catch::Contains("opt.rate") && Catch::Contains("too small to shear"));
  s.rate = 2 * min_shear_per_step / s.state.dt;
  CHECK_NOTHROW(sllod_shear(p, s));
  s.state.dt = 1e-300;  // issue 31 (b), (c): the particles do not move in the run
  CHECK_THROWS_WITH(sllod_shear(p, s), Catch::Contains("state.dt") && Catch::Contains("too small"));
  GreenKuboOptions g;
  g.state.particles = 64, g.state.steps = 400, g.state.equilibration = 40, g.t_max = 0.5;
  g.runs = max_runs;  // issue 31 (h): grew past 4.8 GB into bad_alloc
  REQUIRE(g.runs * green_kubo_run_memory(g, p) > max_md_memory);
  CHECK_THROWS_WITH(green_kubo(p, g), Catch::Contains("opt.runs") && Catch::Contains("MB"));
  // the estimate has the size of what a run holds: its correlators dominate, 2·D·N channels
  g.diffusion = false;
  CHECK(green_kubo_run_memory(g, p) < 0.2 * [&] { GreenKuboOptions d = g; d.diffusion = true; return green_kubo_run_memory(d, p); }());
}

TEST_CASE("the production is never shorter than the steps asked: at most a sixteenth more", "[sllod][heat_flow][md][faults]") {
  // issue 31: SLLOD and heat flow ran per · nfine steps, so --steps 400 ran 256 (36 % short)
  const Potential p = parse_potential("lucy:dim=2");
  for (long steps : {400L, 257L, 2000L}) {
    SllodOptions s;
    s.state.particles = 64, s.state.steps = steps, s.state.equilibration = 0;
    const long run = sllod_shear(p, s).run.steps;
    CHECK(run >= steps);
    CHECK(run <= steps + steps / 16);
    EosOptions e;
    e.state = s.state;
    const long eos = md_eos(p, e).run.steps;
    CHECK(eos >= steps);
    CHECK(eos <= steps + steps / 16);
  }
  HeatFlowOptions h;
  h.state.particles = 512, h.state.steps = 400, h.state.equilibration = 0, h.slabs = 16;
  const long heat = heat_flow(p, h).run.steps;
  CHECK(heat >= 400);
  CHECK(heat <= 400 + 400 / 16);
}

TEST_CASE("green-kubo's blocks cover the steps asked: ceil(steps / blocks) each", "[green_kubo][md][faults]") {
  // They were ⌊steps/blocks⌋ long: a production up to blocks − 1 steps short.
  const Potential p = parse_potential("lucy:dim=2");
  GreenKuboOptions g;
  g.state.particles = 64, g.state.steps = 401, g.state.equilibration = 0;
  g.runs = 1, g.blocks = 4, g.t_max = 0.5, g.diffusion = false, g.threads = 1;
  const GreenKuboResult r = green_kubo(p, g);
  CHECK(r.run.steps == 404);  // 4 blocks of 101
}

TEST_CASE("zero-rate fit: a chi^2 its errors reject is not ok", "[sllod][faults]") {
  auto run = [](double rate, double eta, double err) {
    SllodResult r;
    r.rate = rate, r.eta = eta, r.eta_error = err;
    return r;
  };
  // three rates on a line within their errors: ok
  const ZeroRateFitResult good = zero_rate_viscosity({run(0.1, 1.01, 0.02), run(0.2, 0.99, 0.02), run(0.4, 0.97, 0.02)});
  CHECK(good.status == Status::ok);
  // issue 31 (b): the fit through rounding-level errors had chi2/dof 6e27 and status ok
  const ZeroRateFitResult bad = zero_rate_viscosity({run(0.1, 0.39, 1.5e-15), run(0.2, 0.197, 7.6e-16), run(0.4, 0.098, 3.8e-16)});
  CHECK(bad.chi2_dof > 1e20);
  CHECK(bad.status == Status::inaccurate);
  // chi2 = 16 on one degree of freedom: probability 6e-5 < min_fit_probability
  const ZeroRateFitResult off = zero_rate_viscosity({run(0.1, 1.0, 0.01), run(0.2, 1.0 + 0.0653, 0.01), run(0.4, 1.0, 0.01)});
  CHECK(off.chi2_dof > 10);
  CHECK(off.status == Status::inaccurate);
  // two rates: no chi2, the fit's own error decides
  CHECK(zero_rate_viscosity({run(0.1, 1.0, 0.01), run(0.2, 1.0, 0.01)}).status == Status::ok);
}

TEST_CASE("enskog: contact values, hard-body inversion, ratios", "[enskog]") {
  CHECK(henderson_contact_value(0) == 1);
  CHECK(carnahan_starling_contact_value(0) == 1);
  // Henderson at φ = 0.4: (1 − 0.175)/0.36; Carnahan–Starling at φ = 0.3: 0.85/0.343.
  CHECK(henderson_contact_value(0.4) == Approx(0.825 / 0.36).epsilon(1e-14));
  CHECK(carnahan_starling_contact_value(0.3) == Approx(0.85 / 0.343).epsilon(1e-14));
  for (int dim : {2, 3})
    for (double phi : {0.05, 0.3, 0.45}) {
      const double rho = 2.5, per = dim == 2 ? 2 : 4;
      const EquivalentHardBodyResult h = equivalent_hard_body(dim, rho, 1 + per * phi * contact_value(dim, phi));
      CHECK(h.packing == Approx(phi).epsilon(1e-12));
      const double sigma = dim == 2 ? std::sqrt(4 * phi / (M_PI * rho)) : std::cbrt(6 * phi / (M_PI * rho));
      CHECK(h.sigma == Approx(sigma).epsilon(1e-12));
      CHECK(h.status == Status::ok);
    }
  // The dilute limit: all ratios → 1; the Enskog minimum of η/η0 in 3D near bρ ≈ 1.1 (Chapman & Cowling).
  const EnskogResult one = enskog_ratios(2, 0, 1);
  CHECK(one.eta == 1);
  CHECK(one.kappa == 1);
  const EnskogResult r = enskog_ratios(3, 1.0, 1.0 + 0.625);
  CHECK(r.eta == Approx(1 / 1.625 + 0.8 + 0.7614 * 1.625).epsilon(1e-14));
  const EquivalentHardBodyResult none = equivalent_hard_body(2, 4, 0.9);
  CHECK(none.status == Status::degenerate);
  CHECK(none.ratios.eta == 1);
  CHECK_THROWS_AS(equivalent_hard_body(4, 1, 2), InvalidArgument);
  CHECK_THROWS_AS(henderson_contact_value(1), InvalidArgument);
}

TEST_CASE("heat flow: exchanges conserve energy, the profile rises from the cold to the hot layer", "[heat_flow]") {
  // Lucy 2D at ρ = 4, kT = 1 in an elongated box (Lx = 4 Ly = 22.6): the cold layer is the
  // coldest, the hot layer the hottest, the energy drift is the integrator's only.
  const Potential p = parse_potential("lucy:dim=2");
  HeatFlowOptions h;
  h.state.particles = 512, h.state.steps = 8000, h.state.equilibration = 500, h.state.elongation = 4;
  h.slabs = 32, h.swap_every = 20;
  const HeatFlowResult r = heat_flow(p, h);
  REQUIRE(r.run.status == Status::ok);
  CHECK(r.swaps == 400);
  CHECK(r.run.energy_drift < 5e-4);
  CHECK(r.T_cold == Approx(*std::min_element(r.slab_T.begin(), r.slab_T.end())));
  CHECK(r.T_hot == Approx(*std::max_element(r.slab_T.begin(), r.slab_T.end())));
  CHECK(r.run.temperature == Approx(1).epsilon(0.02));
  CHECK(r.kappa > 3 * r.kappa_error);
  // Both halves rise from the cold layer to the hot one.
  CHECK(r.slab_T[2] < r.slab_T[8]);
  CHECK(r.slab_T[8] < r.slab_T[14]);
  CHECK(r.slab_T[30] < r.slab_T[24]);
  CHECK(r.slab_T[24] < r.slab_T[18]);
  HeatFlowOptions bad = h;
  bad.slabs = 7;
  CHECK_THROWS_AS(heat_flow(p, bad), InvalidArgument);
}

TEST_CASE("heat flow kappa equals green-kubo kappa, Lucy 3D at rho = 4, kT = 1", "[heat_flow][green_kubo][long]") {
  // 3D, where the tails are integrable; the boxes are long enough (N = 1000 periodic for GK;
  // Lx = 3 Ly ≈ 15 for the heat flow) that both are within a few percent of their large-box values
  // (docs/md_transport.md, "Heat conductivity").
  const Potential p = parse_potential("lucy:dim=3");
  GreenKuboOptions g;
  g.state.particles = 1000, g.state.steps = 12000, g.state.equilibration = 500;
  g.runs = 2, g.blocks = 3, g.t_max = 5, g.t_cut = 5, g.threads = 2, g.diffusion = false;
  const GreenKuboResult gk = green_kubo(p, g);
  HeatFlowOptions h;
  h.state.particles = 1536, h.state.steps = 6000, h.state.equilibration = 500, h.state.elongation = 3;
  h.slabs = 24, h.swap_every = 20;
  const HeatFlowResult hf = heat_flow(p, h);
  INFO("GK " << gk.kappa.value << " ± " << gk.kappa.error << ", heat flow " << hf.kappa << " ± " << hf.kappa_error);
  CHECK(std::abs(gk.kappa.value - hf.kappa) < 3 * std::hypot(gk.kappa.error, hf.kappa_error));
  CHECK(hf.kappa_error < 0.15 * hf.kappa);
}

namespace {

/// The LAMMPS cross-checks run where lmp is installed and say so where it is not.
bool lammps_or_warn(const LammpsOptions& lo) {
  if (lammps_available(lo)) return true;
  WARN("lmp not found: the LAMMPS cross-check is skipped (apt-get install lammps)");
  return false;
}

}  // namespace

TEST_CASE("lammps engine: the same Green-Kubo eta, kappa and shear eta as the native engine", "[lammps][long]") {
  const LammpsOptions lo;
  if (!lammps_or_warn(lo)) return;
  const Potential p = parse_potential("lucy:dim=2");
  GreenKuboOptions g;
  g.state.particles = 256, g.state.steps = 24000, g.state.equilibration = 1000;
  g.runs = 2, g.blocks = 6, g.t_max = 2, g.t_cut = 2, g.threads = 2, g.diffusion = false;
  const GreenKuboResult a = green_kubo(p, g), b = lammps_green_kubo(p, g, lo);
  INFO("eta native " << a.eta.value << " ± " << a.eta.error << ", LAMMPS " << b.eta.value << " ± " << b.eta.error);
  INFO("kappa native " << a.kappa.value << " ± " << a.kappa.error << ", LAMMPS " << b.kappa.value << " ± " << b.kappa.error);
  CHECK(std::abs(a.eta.value - b.eta.value) < 3 * std::hypot(a.eta.error, b.eta.error));
  CHECK(std::abs(a.kappa.value - b.kappa.value) < 3 * std::hypot(a.kappa.error, b.kappa.error));
  CHECK(b.run.temperature == Approx(1).epsilon(0.01));
  CHECK(b.PV_pot == Approx(a.PV_pot).epsilon(0.003));
  SllodOptions s;
  s.state.particles = 256, s.state.steps = 20000, s.state.equilibration = 1000, s.rate = 0.2;
  const SllodResult x = sllod_shear(p, s), y = lammps_shear(p, s, lo);
  INFO("shear native " << x.eta << " ± " << x.eta_error << ", LAMMPS " << y.eta << " ± " << y.eta_error);
  CHECK(std::abs(x.eta - y.eta) < 3 * std::hypot(x.eta_error, y.eta_error));
  // The table: φ and −φ′ at the tabulated points are ktc's own.
  const std::string t = lammps_table(p, 11);
  CHECK(t.find("\nKTC\nN 11 R ") != std::string::npos);
  CHECK(t.find("\n11 1 0 0\n") != std::string::npos);  // ends at the cut-off with φ = F = 0
  CHECK_THROWS_AS(lammps_table(parse_potential("lj"), 10), InvalidArgument);
}

TEST_CASE("lammps engine: the same heat-flow kappa as the native engine", "[lammps][long]") {
  // Müller-Plathe in both: the same layers, swap period and box; LAMMPS' own exchange (fix
  // thermal/conductivity), thermostat (Nosé–Hoover) and integrator, reduced by the same block
  // summary. Independent trajectories: agreement within the combined errors.
  const LammpsOptions lo;
  if (!lammps_or_warn(lo)) return;
  const Potential p = parse_potential("lucy:dim=2");
  HeatFlowOptions h;
  h.state.particles = 512, h.state.steps = 20000, h.state.equilibration = 2000, h.state.elongation = 4;
  h.slabs = 16, h.swap_every = 20, h.blocks = 8;
  const HeatFlowResult a = heat_flow(p, h), b = lammps_heat_flow(p, h, lo);
  INFO("kappa native " << a.kappa << " ± " << a.kappa_error << ", LAMMPS " << b.kappa << " ± " << b.kappa_error);
  INFO("flux native " << a.flux << " ± " << a.flux_error << ", LAMMPS " << b.flux << " ± " << b.flux_error);
  CHECK(b.run.status == Status::ok);
  CHECK(std::abs(a.kappa - b.kappa) < 3 * std::hypot(a.kappa_error, b.kappa_error));
  CHECK(std::abs(a.flux - b.flux) < 3 * std::hypot(a.flux_error, b.flux_error));
  CHECK(b.run.temperature == Approx(1).epsilon(0.03));
  CHECK(b.T_hot > b.T_cold);
  CHECK(b.slab_T.size() == 16u);
}

TEST_CASE("corresponding states (Table 1): the range-h fluid's eta, kappa, D and SLLOD eta map onto h = 1", "[green_kubo][sllod][scaling]") {
  // Hoover & Hess's mapping (ktc/sph/scaling.hpp): density h^-D, temperature h^-D, mass h^-D-2, time
  // kept. The scaled run is the same trajectory in a scaled space, so short runs agree to rounding
  // (chaos has no time to amplify it), not just within errors.
  for (int dim : {2, 3}) {
    const double h = 1.7;
    const Potential p1 = Lucy(dim, 1), ph = Lucy(dim, h);
    auto gk = [&](const Potential& p, double scale_rho, double scale_T, double scale_m) {
      GreenKuboOptions g;
      g.state.particles = dim == 2 ? 256 : 343, g.state.steps = 400, g.state.equilibration = 100;
      g.state.density = 4 * scale_rho, g.state.temperature = 1 * scale_T, g.state.mass = scale_m;
      g.runs = 1, g.blocks = 2, g.t_max = 0.5, g.t_cut = 0.5;
      return green_kubo(p, g);
    };
    const double hd = std::pow(h, dim);
    const GreenKuboResult a = gk(p1, 1, 1, 1), b = gk(ph, 1 / hd, 1 / hd, std::pow(h, -dim - 2));
    INFO("dim " << dim);
    CHECK(b.eta.value == Approx(a.eta.value * scale_factor(Quantity::viscosity, dim, h)).epsilon(1e-7));
    CHECK(b.kappa.value == Approx(a.kappa.value * scale_factor(Quantity::conductivity, dim, h)).epsilon(1e-7));
    CHECK(b.density * b.D.value == Approx(a.density * a.D.value * scale_factor(Quantity::density_diffusion, dim, h)).epsilon(1e-7));
    SllodOptions s1, sh;
    s1.state.particles = sh.state.particles = 256, s1.state.steps = sh.state.steps = 400;
    s1.state.equilibration = sh.state.equilibration = 100, s1.rate = sh.rate = 0.3;
    s1.state.density = 4, sh.state.density = 4 / hd, sh.state.temperature = 1 / hd, sh.state.mass = std::pow(h, -dim - 2);
    const SllodResult x = sllod_shear(p1, s1), y = sllod_shear(ph, sh);
    CHECK(y.eta == Approx(x.eta * scale_factor(Quantity::viscosity, dim, h)).epsilon(1e-7));
  }
}

TEST_CASE("sllod at zero rate is equilibrium MD: no mean shear stress or normal-stress difference", "[sllod]") {
  // (Its pressure against the EOS MD: "the pressure-tensor trace equals the EOS MD's pressure".)
  const Potential p = parse_potential("lucy:dim=2");
  SllodOptions s;
  s.state.particles = 256, s.state.steps = 8000, s.state.equilibration = 500, s.rate = 0;
  const SllodResult r = sllod_shear(p, s);
  CHECK(std::isnan(r.eta));
  CHECK(std::abs(r.P_xy) < 4 * r.P_xy_error);
  CHECK(std::abs(r.N1) < 4 * r.N1_error);
  CHECK(r.run.temperature == Approx(1).epsilon(1e-12));
  CHECK(r.run.momentum < 1e-10);
}
