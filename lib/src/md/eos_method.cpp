// The EOS's description (ktc/md/eos_method.hpp): its options and columns as data.
#include <ktc/md/eos_method.hpp>

namespace ktc {
namespace {

std::vector<MethodColumn<EosResult>> eos_columns() {
  using R = EosResult;
  return {
      {"N", "particles", +[](const R& r) { return r.particles; }},
      {"ensemble", "isokinetic (at T) or isoenergetic (at E)", +[](const R& r) { return to_string(r.ensemble); },
       {to_string(Ensemble::isoenergetic), to_string(Ensemble::isokinetic)}},
      {"E_pot", "potential energy per particle", +[](const R& r) { return r.E_pot; }},
      {"E_pot_error", "its standard error", +[](const R& r) { return r.E_pot_error; }},
      {"E_kin", "kinetic energy per particle", +[](const R& r) { return r.E_kin; }},
      {"PV_pot", "potential part of PV/N", +[](const R& r) { return r.PV_pot; }},
      {"PV_pot_error", "its standard error", +[](const R& r) { return r.PV_pot_error; }},
      {"PV_kin", "kinetic part of PV/N", +[](const R& r) { return r.PV_kin; }},
      {"T", "the measured temperature", +[](const R& r) { return r.run.temperature; }},
      {"E_total", "E_pot + E_kin", +[](const R& r) { return r.E_pot + r.E_kin; }},
      {"E_kin_error", "its standard error", +[](const R& r) { return r.E_kin_error; }},
      {"energy_drift", "relative energy drift before any rescaling", +[](const R& r) { return r.run.energy_drift; }},
      {"steps", "steps run", +[](const R& r) { return r.run.steps; }},
      {"status", "the run's status", +[](const R& r) { return r.run.status; }},
  };
}

}  // namespace

const Method<EosOptions, EosResult>& eos_method() {
  using O = EosOptions;
  static const Method<O, EosResult> m{"md_eos", "the equation of state by MD (isokinetic or isoenergetic)",
                                      {{"blocks", "coarsest blocking level of the errors", OptionKind::count, field(&O::blocks)}},
                                      eos_columns(), "ktc-eos"};
  return m;
}

}  // namespace ktc
