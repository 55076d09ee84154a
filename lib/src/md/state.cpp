// The MD state, its run information and its validation: see ktc/md/state.hpp.
#include <ktc/md/state.hpp>

#include <ktc/core/constants.hpp>
#include <ktc/core/error.hpp>
#include <ktc/potential/potential.hpp>

#include "core/enum_names.hpp"

#include <algorithm>

#include <cmath>

namespace ktc {

const char* to_string(Thermostat t) noexcept {
  return t == Thermostat::gaussian ? "gaussian" : (t == Thermostat::rescale ? "rescale" : "none");
}

const char* to_string(Integrator i) noexcept { return i == Integrator::rk4 ? "rk4" : "verlet"; }

Thermostat thermostat_from_string(const std::string& name) {
  return detail::enum_from_string("thermostat_from_string", name, {Thermostat::gaussian, Thermostat::rescale, Thermostat::none});
}

Integrator integrator_from_string(const std::string& name) {
  return detail::enum_from_string("integrator_from_string", name, {Integrator::rk4, Integrator::verlet});
}

RunInfo combine(const std::vector<RunInfo>& runs) {
  RunInfo out;
  double T = 0;
  for (const RunInfo& r : runs) {
    if (r.status == Status::unstable) return r;
    out.steps += r.steps, out.force_evaluations += r.force_evaluations, out.pair_evaluations += r.pair_evaluations;
    out.list_builds += r.list_builds;
    T += r.temperature;
    out.energy_drift = std::fmax(out.energy_drift, r.energy_drift), out.momentum = std::fmax(out.momentum, r.momentum);
    if (worst(out.status, r.status) != out.status) out.status = r.status, out.reason = r.reason;
  }
  if (!runs.empty()) out.temperature = T / static_cast<double>(runs.size());
  return out;
}

void validate(const char* fn, const MdState& s) {
  if (s.particles < 2) throw InvalidArgument(fn, "state.particles", format_value(static_cast<double>(s.particles)), "must be ≥ 2");
  require_positive(fn, "state.density", s.density);
  require_positive(fn, "state.temperature", s.temperature);
  require_positive(fn, "state.dt", s.dt);
  require_positive(fn, "state.mass", s.mass);
  require_positive(fn, "state.boltzmann", s.boltzmann);
  require_nonnegative(fn, "state.skin", s.skin);
  if (s.steps < 1) throw InvalidArgument(fn, "state.steps", format_value(static_cast<double>(s.steps)), "must be ≥ 1");
  require_positive(fn, "state.elongation", s.elongation);
  if (s.equilibration < 0)
    throw InvalidArgument(fn, "state.equilibration", format_value(static_cast<double>(s.equilibration)), "must be ≥ 0");
  require_positive(fn, "state.max_energy_drift", s.max_energy_drift);
  if (s.particles > max_md_particles)
    throw InvalidArgument(fn, "state.particles", std::to_string(s.particles),
                          "more than the " + std::to_string(max_md_particles) + " an MD run takes");
  if (s.steps > max_md_steps - s.equilibration)
    throw InvalidArgument(fn, "state.steps", std::to_string(s.steps),
                          "equilibration + steps exceed " + std::to_string(max_md_steps));
}

namespace {
/// max |φ″| over the radii of [core, range) that a pair reaches at this temperature (φ ≤
/// accessible_energy · kT; a steep repulsion's inner wall is never visited), by central differences
/// of φ′ on a uniform grid.
double max_curvature(const Potential& p, double kT) {
  const double a = p.core(), b = p.range(), h = (b - a) * 1e-6;
  constexpr int n = 2000;
  double c = 0;
  for (int k = 0; k < n; ++k) {
    const double r = a + (b - a) * (k + 0.5) / n;
    if (!(p.phi(r) <= accessible_energy * kT)) continue;
    c = std::max(c, std::abs(p.dphi(r + h) - p.dphi(r - h)) / (2 * h));
  }
  return c;
}

/// The run, equilibration included, must last at least min_run_fraction of the fastest time scale
/// tau: a shorter one (dt = 1e-300) reports its starting lattice as the fluid.
void require_run_moves(const char* fn, const MdState& s, double tau) {
  const double steps = static_cast<double>(s.equilibration) + static_cast<double>(s.steps);
  if (steps * s.dt >= min_run_fraction * tau) return;
  throw InvalidArgument(fn, "state.dt", format_value(s.dt),
                        "too small for the run to move the particles: (equilibration + steps)·dt = " + format_value(steps * s.dt) +
                            " is less than " + format_value(min_run_fraction) + " of the fastest time scale " + format_value(tau) +
                            "; at least " + format_value(min_run_fraction * tau / steps) + " at these steps");
}

}  // namespace

void validate_time_step(const char* fn, const MdState& s, const Potential& p) {
  if (!std::isfinite(p.range())) return;  // the engines refuse such a potential themselves
  const double crossing = p.range() / std::sqrt(s.boltzmann * s.temperature / s.mass);
  const double curvature = max_curvature(p, s.boltzmann * s.temperature), bend = curvature > 0 ? std::sqrt(s.mass / curvature) : crossing;
  const double tau = std::min(crossing, bend);
  if (!(s.dt <= max_step_fraction * tau))
    throw InvalidArgument(fn, "state.dt", format_value(s.dt),
                          "too large for the potential at this temperature, T = " + format_value(s.temperature) + ": the fastest time scale is " + format_value(tau) +
                              " (range/(kT/m)^1/2 = " + format_value(crossing) + ", (m/max|phi''|)^1/2 = " +
                              format_value(bend) + "); at most " + format_value(max_step_fraction * tau));
  require_run_moves(fn, s, tau);
}

double md_memory(const Potential& p, long particles, double density, double skin, double per_particle, double per_pair) {
  const double n = static_cast<double>(particles), rc = p.range() * (1 + skin);
  const double ball = p.dim() == 2 ? pi * rc * rc : 4 * pi / 3 * rc * rc * rc;
  const double pairs = 0.5 * n * std::min(n, density * ball + 1);  // the half list within range + skin
  return n * per_particle + per_pair * pairs;
}

double md_memory_estimate(const MdState& s, const Potential& p, Integrator integrator) {
  // x, v, f, unwrap, ref, trial copy (3 doubles each); id; key; start — and per pair a 4-byte
  // partner and a 1-byte image code. RK4: its start positions, stage velocities and accelerations,
  // weighted sums (3 doubles each) and a rebuild's saved ids and unwrapping shifts.
  const double rk4 = integrator == Integrator::rk4 ? 5 * 3 * 8 + 4 + 3 * 8 : 0;
  return md_memory(p, s.particles, s.density, s.skin, 6 * 3 * 8 + 4 + 8 + 8 + rk4, 5);
}

void require_md_memory(const char* fn, double bytes, long particles) {
  if (bytes > max_md_memory)
    throw InvalidArgument(fn, "state.particles", std::to_string(particles),
                          "the run would need about " + format_value(std::round(bytes / 1e6)) + " MB, more than the " +
                              format_value(std::round(max_md_memory / 1e6)) + " MB limit");
}

void require_runs_memory(const char* fn, double bytes_each, long runs) {
  const double bytes = bytes_each * static_cast<double>(runs);
  if (bytes > max_md_memory)
    throw InvalidArgument(fn, "opt.runs", std::to_string(runs),
                          "the runs held together would need about " + format_value(std::round(bytes / 1e6)) + " MB (" +
                              format_value(std::round(bytes_each / 1e3)) + " kB each), more than the " +
                              format_value(std::round(max_md_memory / 1e6)) + " MB limit");
}

void validate_run(const char* fn, const MdState& s, const Potential& p, Integrator integrator) {
  validate(fn, s);  // the time step, the box and the memory are judged against a valid state
  check_all({[&] { validate_time_step(fn, s, p); }, [&] { validate_box(fn, s, p); },
             [&] { validate_memory(fn, s, p, integrator); }});
}

void validate_box(const char* fn, const MdState& s, const Potential& p) {
  if (!std::isfinite(p.range()) || p.core() > 0) return;  // PairEngine says why (no finite range, a hard core)
  double L[3];
  box_sides(s, p.dim(), L);
  for (int d = 0; d < p.dim(); ++d)
    if (!(L[d] >= 2 * p.range()))
      throw InvalidArgument(fn, "box", format_value(L[d]),
                            "must be at least two ranges wide (" + format_value(2 * p.range()) +
                                "): more particles, a lower density or a shorter range");
}

void validate_memory(const char* fn, const MdState& s, const Potential& p, Integrator integrator) {
  if (std::isfinite(p.range())) require_md_memory(fn, md_memory_estimate(s, p, integrator), s.particles);
}

void box_sides(const MdState& s, int dim, double out[3]) {
  const double ly = std::pow(static_cast<double>(s.particles) / (s.density * s.elongation), 1.0 / dim);
  out[0] = s.elongation * ly, out[1] = ly, out[2] = dim == 3 ? ly : 0.0;
}

}  // namespace ktc
