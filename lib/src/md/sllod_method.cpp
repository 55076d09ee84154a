// SLLOD's description (ktc/md/sllod_method.hpp): its options and columns as data.
#include <ktc/md/sllod_method.hpp>

namespace ktc {
namespace {

std::vector<MethodColumn<SllodResult>> sllod_columns() {
  using R = SllodResult;
  return {
      {"N", "particles", +[](const R& r) { return r.particles; }},
      {"eta", "-<P_xy>/rate", +[](const R& r) { return r.eta; }},
      {"eta_error", "its standard error", +[](const R& r) { return r.eta_error; }},
      {"rate", "the shear rate", +[](const R& r) { return r.rate; }},
      {"P_xy", "the shear stress", +[](const R& r) { return r.P_xy; }},
      {"P_xy_error", "its standard error", +[](const R& r) { return r.P_xy_error; }},
      {"N1", "first normal-stress difference", +[](const R& r) { return r.N1; }},
      {"N1_error", "its standard error", +[](const R& r) { return r.N1_error; }},
      {"N2", "second normal-stress difference (3D)", +[](const R& r) { return r.N2; }},
      {"N2_error", "its standard error", +[](const R& r) { return r.N2_error; }},
      {"T_measured", "the measured temperature of the peculiar motion", +[](const R& r) { return r.run.temperature; }},
      {"PV_pot", "potential part of PV/N", +[](const R& r) { return r.PV_pot; }},
      {"PV_pot_error", "its standard error", +[](const R& r) { return r.PV_pot_error; }},
      {"momentum", "|total momentum| at the end, relative", +[](const R& r) { return r.run.momentum; }},
      {"steps", "steps run", +[](const R& r) { return r.run.steps; }},
      {"status", "the run's status", +[](const R& r) { return r.run.status; }},
      {"stop", "what ended the run", +[](const R& r) { return stop_name(r.target); }, stop_names()},
  };
}

}  // namespace

const Method<SllodOptions, SllodResult>& sllod_method() {
  using O = SllodOptions;
  static const Method<O, SllodResult> m{"sllod_shear", "SLLOD shear flow with Lees-Edwards boundaries: eta(rate), N1, N2",
                                        {{"blocks", "coarsest blocking level of the errors", OptionKind::count, field(&O::blocks)}},
                                        sllod_columns(), "ktc-md-transport shear"};
  return m;
}

}  // namespace ktc
