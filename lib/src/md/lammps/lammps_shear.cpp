// lammps_shear (ktc/md/lammps/lammps.hpp): its deck and the reading of its averages.
#include <ktc/md/lammps/lammps.hpp>

#include <ktc/md/state.hpp>

#include "core/blocking.hpp"
#include "md/lammps/decks.hpp"
#include "md/lammps/output_reader.hpp"
#include "md/lammps/run_lammps.hpp"
#include "md/lammps/work_dir.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace ktc {

using namespace detail::lammps;

namespace {

std::string shear_deck(const Potential& p, const SllodOptions& opt, const LammpsOptions& lo, long per, long nfine) {
  const MdState& s = opt.state;
  double L[3];
  box_sides(s, p.dim(), L);
  std::ostringstream o;
  o << deck_head(p, s, lo) << "velocity all ramp vx 0.0 " << num(opt.rate * L[1]) << " y 0.0 " << num(L[1]) << " sum yes units box\n"
    << "compute tdef all temp/deform\nfix nvt all nvt temp " << num(s.temperature) << ' ' << num(s.temperature) << ' '
    << num(100 * s.dt) << "\nfix_modify nvt temp tdef\nfix def all deform 1 xy erate " << num(opt.rate) << " remap v flip yes\n";
  if (p.dim() == 2) o << "fix 2d all enforce2d\n";
  o << "compute P all pressure tdef\ncompute Pv all pressure NULL virial\n"
    << "variable pxy equal c_P[4]\nvariable n1 equal c_P[1]-c_P[2]\nvariable n2 equal c_P[2]-c_P[3]\n"
    << "run " << s.equilibration << "\nreset_timestep 0\nfix avg all ave/time 1 " << per << ' ' << per
    << " v_pxy v_n1 v_n2 c_tdef c_Pv file " << file::shear << "\n"
    << "run " << per * nfine << "\n";
  return o.str();
}

}  // namespace

SllodResult lammps_shear(const Potential& p, const SllodOptions& opt, const LammpsOptions& lo) {
  const char* fn = "lammps_shear";
  validate(fn, lo);
  validate(fn, opt.state);
  refuse_target(fn, opt.target);
  if (!(opt.rate > 0)) throw InvalidArgument(fn, "opt.rate", format_value(opt.rate), "must be > 0");
  if (opt.blocks < 2 || opt.state.steps < opt.blocks)
    throw InvalidArgument(fn, "opt.blocks", format_value(opt.blocks), "must be ≥ 2 and ≤ steps");
  // Whole fine blocks covering the steps asked, as the native engine's (md/sllod.cpp).
  const detail::FineBlocks fine = detail::covering_blocks(opt.state.steps, opt.blocks);
  const long nfine = fine.count, per = fine.per;
  WorkDir dir(lo.workdir, "shear");
  write_inputs(dir, p, opt.state, lo, true, shear_deck(p, opt, lo, per, nfine));
  run_lammps(dir, lo, {file::shear});
  // Production starts at timestep 0; with per = 1 LAMMPS also writes the start's sample there.
  const Output out = read_time_averages(dir / file::shear, 5);
  const std::vector<Block> rows = production(out, 0, per, nfine);
  std::vector<double> pxy, n1, n2, T, pv;
  double L[3];
  box_sides(opt.state, p.dim(), L);
  const double V = p.dim() == 2 ? L[0] * L[1] : L[0] * L[1] * L[2];
  const double N = static_cast<double>(opt.state.particles), D = p.dim(), dof = (D * N - D) / (D * N);
  for (const Block& b : rows) {
    const std::vector<double>& r = b.rows[0];
    if (!(r[3] > 0)) fail_at(out.path, b.line, "temperature " + format_value(r[3]) + " is not > 0");
    pxy.push_back(r[0]), n1.push_back(r[1]), n2.push_back(r[2]), T.push_back(r[3] * dof), pv.push_back(r[4] * V / N);
  }
  const auto bs = [&](const std::vector<double>& v) { return detail::block_stats(v, opt.blocks); };
  const detail::BlockStats a = bs(pxy), b = bs(n1), c = bs(n2), t = bs(T), q = bs(pv);
  SllodResult r;
  r.density = opt.state.density, r.rate = opt.rate, r.particles = opt.state.particles, r.run.temperature = t.mean;
  r.P_xy = a.mean, r.P_xy_error = a.stderr_, r.eta = -a.mean / opt.rate, r.eta_error = a.stderr_ / opt.rate;
  r.N1 = b.mean, r.N1_error = b.stderr_;
  r.N2 = p.dim() == 3 ? c.mean : not_measured, r.N2_error = p.dim() == 3 ? c.stderr_ : not_measured;
  r.PV_pot = q.mean, r.PV_pot_error = q.stderr_;  // the momentum: not measured
  r.run.steps = opt.state.equilibration + per * nfine;
  for (double x : {r.P_xy, r.run.temperature, r.PV_pot})
    if (!std::isfinite(x)) r.run.status = Status::degenerate;
  r.run.status = check_error(r.run.status, r.eta, r.eta_error);  // as the native engine (md/sllod.cpp)
  return r;
}

}  // namespace ktc
