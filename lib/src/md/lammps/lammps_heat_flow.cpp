// lammps_heat_flow (ktc/md/lammps/lammps.hpp): its deck and the reading of its layers and moved energy.
#include <ktc/md/lammps/lammps.hpp>

#include <ktc/md/state.hpp>

#include "core/blocking.hpp"
#include "md/lammps/decks.hpp"
#include "md/lammps/output_reader.hpp"
#include "md/lammps/run_lammps.hpp"
#include "md/lammps/work_dir.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace ktc {

using namespace detail::lammps;

namespace {

/// Müller-Plathe in LAMMPS: `fix thermal/conductivity` (the hottest particle of the lowest layer
/// and the coldest of the middle one swap velocities every `swap` steps, as the native engine),
/// the layer temperatures by `fix ave/chunk ... temp` (every step, one output per block) and the
/// energy moved by `fix ave/time` on the fix's cumulative scalar, read at each block's end (its
/// value at the start of production goes to moved0.dat). The production starts at timestep 0 again:
/// LAMMPS writes on multiples of a block's length, which the transient need not be (the transient
/// is a whole number of exchanges, so the exchanges keep their phase).
std::string heat_deck(const Potential& p, const HeatFlowOptions& opt, const LammpsOptions& lo, long transient, long per,
                      long nfine) {
  const MdState& s = opt.state;
  std::ostringstream o;
  o << deck_head(p, s, lo) << "fix nvt all nvt temp " << num(s.temperature) << ' ' << num(s.temperature) << ' '
    << num(100 * s.dt) << "\n";
  if (p.dim() == 2) o << "fix 2d all enforce2d\n";
  o << "run " << s.equilibration << "\nunfix nvt\nvelocity all scale " << num(s.temperature) << "\nfix nve all nve\n";
  if (p.dim() == 2) o << "unfix 2d\nfix 2d all enforce2d\n";
  o << "reset_timestep 0\nfix mp all thermal/conductivity " << opt.swap_every << " x " << opt.slabs << " swap 1\n"
    << "run " << transient << "\nprint \"$(f_mp:%.17g)\" file " << file::moved0 << "\nreset_timestep 0\n"
    << "compute layers all chunk/atom bin/1d x lower " << num(1.0 / opt.slabs) << " units reduced\n"
    << "fix prof all ave/chunk 1 " << per << ' ' << per << " layers temp file " << file::profile << " format \" %.17g\"\n"
    << "fix moved all ave/time " << per << " 1 " << per << " f_mp file " << file::moved << " format \" %.17g\"\n"
    << "run " << per * nfine << "\n";
  return o.str();
}

/// The heat-flow blocks: per block the layer counts and temperatures (ave/chunk rows: layer,
/// coordinate, count, temperature) and the energy moved since the previous block.
std::vector<HeatBlock> heat_blocks(const WorkDir& dir, const HeatFlowOptions& opt, int dim, long per, long nfine) {
  // Production starts at timestep 0 (reset after the transient); LAMMPS may also write a row there.
  const Output prof_out = read_windows(dir / file::profile, {3, opt.slabs, 4, false});
  const Output moved_out = read_time_averages(dir / file::moved, 1);
  const std::vector<Block> prof = production(prof_out, 0, per, nfine), moved = production(moved_out, 0, per, nfine);
  const double dk = dim * opt.state.boltzmann;
  std::vector<HeatBlock> blocks;
  double before = read_single_number(dir / file::moved0);
  for (std::size_t b = 0; b < prof.size(); ++b) {
    HeatBlock h(opt.slabs);
    for (std::size_t l = 0; l < prof[b].rows.size(); ++l) {
      const std::vector<double>& row = prof[b].rows[l];
      if (!(row[2] >= 0 && row[3] >= 0))
        fail_at(prof_out.path, prof[b].line + static_cast<long>(l) + 1, "a negative count or temperature in layer " + std::to_string(l + 1));
      h.count[l] = row[2], h.mv2[l] = row[3] * dk * row[2];
    }
    const double after = moved[b].rows[0][0];
    h.moved = after - before, before = after;
    blocks.push_back(h);
  }
  return blocks;
}

}  // namespace

HeatFlowResult lammps_heat_flow(const Potential& p, const HeatFlowOptions& opt, const LammpsOptions& lo) {
  validate("lammps_heat_flow", lo);
  validate_heat_flow(opt);
  refuse_target("lammps_heat_flow", opt.target);
  const MdState& s = opt.state;
  // Fix thermal/conductivity's value may be read only on multiples of its period: the transient and
  // the blocks are whole numbers of exchanges, the blocks covering the rest of the steps asked.
  const long transient = std::max(1L, s.steps / 5 / opt.swap_every) * opt.swap_every;
  const long swaps = detail::covering_block_length(s.steps - transient, opt.swap_every);
  const detail::FineBlocks fine = detail::covering_blocks(swaps, opt.blocks);
  const long nfine = fine.count, per = fine.per * opt.swap_every;
  WorkDir dir(lo.workdir, "heat");
  write_inputs(dir, p, s, lo, false, heat_deck(p, opt, lo, transient, per, nfine));
  run_lammps(dir, lo, {file::moved0, file::profile, file::moved});
  const std::vector<HeatBlock> blocks = heat_blocks(dir, opt, p.dim(), per, nfine);
  double L[3];
  box_sides(s, p.dim(), L);
  const double area = p.dim() == 2 ? L[1] : L[1] * L[2];
  HeatFlowResult r;
  summarise_heat_blocks(blocks, opt, p.dim(), L[0], area, static_cast<double>(per) * s.dt, r);
  r.swaps = (transient + per * nfine) / opt.swap_every;
  r.run.steps = s.equilibration + transient + per * nfine;  // the energy drift: not measured
  return r;
}

}  // namespace ktc
