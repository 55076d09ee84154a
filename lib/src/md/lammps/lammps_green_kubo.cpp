// lammps_green_kubo (ktc/md/lammps/lammps.hpp): its deck, the reading of its blocks and the runs.
#include <ktc/md/lammps/lammps.hpp>

#include <ktc/core/parallel.hpp>
#include <ktc/md/state.hpp>

#include "core/blocking.hpp"
#include "md/lammps/decks.hpp"
#include "md/lammps/output_reader.hpp"
#include "md/lammps/run_lammps.hpp"
#include "md/lammps/work_dir.hpp"

#include <atomic>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace ktc {

using namespace detail::lammps;

namespace {

std::string gk_deck(const Potential& p, const GreenKuboOptions& opt, const LammpsOptions& lo, long block, long nrep) {
  const MdState& s = opt.state;
  const int dim = p.dim();
  std::ostringstream o;
  o << deck_head(p, s, lo) << "fix eq all nve\nfix eqt all temp/rescale 1 " << num(s.temperature) << ' ' << num(s.temperature)
    << " 0 1.0\n";
  if (dim == 2) o << "fix 2d all enforce2d\n";
  o << "run " << s.equilibration << "\nreset_timestep 0\nunfix eqt\nunfix eq\nvelocity all scale " << num(s.temperature) << "\nfix nve all nve\n"
    << "compute ke all ke/atom\ncompute pe all pe/atom\ncompute st all stress/atom NULL virial\n"
    << "compute flux all heat/flux ke pe st\ncompute P all pressure thermo_temp\ncompute Pv all pressure NULL virial\n";
  const char* stress2[] = {"c_P[4]", "0.5*(c_P[1]-c_P[2])"};
  const char* stress3[] = {"c_P[4]", "c_P[5]", "c_P[6]", "0.5*(c_P[1]-c_P[2])", "0.5*(c_P[2]-c_P[3])"};
  const int ns = dim == 2 ? 2 : 5;
  std::string values;
  for (int k = 0; k < ns; ++k) {
    o << "variable s" << k << " equal " << (dim == 2 ? stress2[k] : stress3[k]) << "\n";
    values += " v_s" + std::to_string(k);
  }
  for (int k = 0; k < dim; ++k) {
    o << "variable j" << k << " equal c_flux[" << k + 1 << "]\n";
    values += " v_j" + std::to_string(k);
  }
  o << "fix cor all ave/correlate 1 " << nrep << ' ' << block << values << " type auto ave one file " << file::corr << "\n"
    << "fix avg all ave/time 1 " << block << ' ' << block << " c_thermo_temp c_Pv file " << file::thermo << "\n"
    << "run " << block * opt.blocks << "\n";
  return o.str();
}

/// One LAMMPS run's blocks: the normalised η and κ correlations, T and PV_pot/N per block.
/// The blocks of a Green–Kubo run: `blocks` windows of ave/correlate (nrep lags of the ns stress
/// and dim heat-flux channels) and of ave/time (T, P_virial), one every `block` steps.
GreenKuboBlocks gk_blocks(const WorkDir& dir, const Potential& p, const MdState& s, long block, long nrep, int blocks) {
  const int dim = p.dim(), ns = dim == 2 ? 2 : 5;
  double L[3];
  box_sides(s, dim, L);
  const double V = dim == 2 ? L[0] * L[1] : L[0] * L[1] * L[2], N = static_cast<double>(s.particles), k = s.boltzmann;
  const Output corr = read_windows(dir / file::corr, {2, nrep, static_cast<std::size_t>(3 + ns + dim), true});
  const Output thermo = read_time_averages(dir / file::thermo, 2);
  const std::vector<Block> windows = production(corr, 0, block, blocks), means = production(thermo, 0, block, blocks);
  GreenKuboBlocks b;
  for (long r = 0; r < nrep; ++r) b.t.push_back(static_cast<double>(r) * s.dt);
  const double dof = (dim * N - dim) / (dim * N);  // LAMMPS' T counts D N − D degrees of freedom, ktc's D N
  for (std::size_t w = 0; w < windows.size(); ++w) {
    const std::vector<double>& mean = means[w].rows[0];
    if (!(mean[0] > 0)) fail_at(thermo.path, means[w].line, "temperature " + format_value(mean[0]) + " is not > 0");
    const double T = mean[0] * dof;
    std::vector<double> ce, ck;
    for (const auto& row : windows[w].rows) {
      double se = 0, sk = 0;
      for (int c = 0; c < ns; ++c) se += row[3 + static_cast<std::size_t>(c)];
      for (int c = 0; c < dim; ++c) sk += row[3 + static_cast<std::size_t>(ns + c)];
      ce.push_back(V / (k * T) * se / ns);
      ck.push_back(sk / (dim * V * k * T * T));
    }
    b.eta.push_back(ce), b.kappa.push_back(ck), b.T.push_back(T), b.pv_pot.push_back(mean[1] * V / N);
  }
  return b;
}

/// The checks of lammps_green_kubo beyond validate(LammpsOptions): the state, runs, blocks, t_max.
void validate_gk(const char* fn, const GreenKuboOptions& o) {
  validate(fn, o.state);
  if (o.runs < 1) throw InvalidArgument(fn, "opt.runs", format_value(o.runs), "must be ≥ 1");
  if (o.blocks < 1) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "must be ≥ 1");
  if (o.runs * o.blocks < 2) throw InvalidArgument(fn, "opt.blocks", format_value(o.blocks), "runs × blocks must be ≥ 2 for an error");
  require_positive(fn, "opt.t_max", o.t_max);
}

}  // namespace

GreenKuboResult lammps_green_kubo(const Potential& p, const GreenKuboOptions& opt, const LammpsOptions& lo) {
  const char* fn = "lammps_green_kubo";
  validate(fn, lo);
  validate_gk(fn, opt);
  refuse_target(fn, opt.target);
  if (opt.points != GreenKuboOptions{}.points)  // LAMMPS correlates every lag up to t_max itself
    throw InvalidArgument(fn, "opt.points", format_value(opt.points),
                          "sets the native engine's multiple-tau correlator (LAMMPS correlates every lag up to t_max)");
  GreenKuboOptions o = opt;
  o.diffusion = false;
  const long block = detail::covering_block_length(o.state.steps, o.blocks), nrep = static_cast<long>(std::ceil(o.t_max / o.state.dt)) + 1;
  if (block < nrep - 1 || block < 1)
    throw InvalidArgument(fn, "opt.t_max", format_value(o.t_max), "is longer than a block");
  std::vector<GreenKuboBlocks> runs(static_cast<std::size_t>(o.runs));
  // One run failed: the loop's stop flag stops the others (their lmp too) and starts no more.
  parallel_for(runs.size(), o.threads, [&](std::size_t r, const std::atomic<bool>& failed) {
    GreenKuboOptions ro = o;
    ro.state.seed += r;
    WorkDir dir(lo.workdir, "run" + std::to_string(r));
    write_inputs(dir, p, ro.state, lo, false, gk_deck(p, ro, lo, block, nrep));
    run_lammps(dir, lo, {file::corr, file::thermo}, &failed);
    runs[r] = gk_blocks(dir, p, ro.state, block, nrep, o.blocks);
  });
  GreenKuboBlocks all;
  for (const GreenKuboBlocks& b : runs) all.append(b);
  GreenKuboResult res;
  res.density = o.state.density, res.particles = o.state.particles;
  summarise_blocks(all, o.t_cut, gk_tail(p.dim()), res);  // D, D_msd, the drift: not measured
  res.run.steps = (o.state.equilibration + block * o.blocks) * o.runs;
  return res;
}

}  // namespace ktc
