// The binary Green–Kubo method's description (ktc/md/green_kubo_binary_method.hpp), and the
// result's named values as its expansion.
#include <ktc/md/green_kubo_binary_method.hpp>

#include <ktc/core/method_columns.hpp>
#include <ktc/md/green_kubo_method.hpp>

namespace ktc {
namespace {

using C = BinaryColumnCell;

const TransportEstimate& species_D(const C& c) { return c.species == 0 ? c.result->D1 : c.result->D2; }

std::vector<MethodColumn<C>> binary_method_columns() {
  return {
      MethodColumn<C>("x_NAME", "the species' mole fraction N_a/N (the counts': round(x N))",
                      +[](const C& c) { return c.species == 0 ? c.result->x1 : c.result->x2; })
          .per(ColumnSpan::species),
      {"D12", "Maxwell-Stefan D12 from the interdiffusion current", +[](const C& c) { return c.result->D12.value; }},
      {"D12_error", "its standard error", +[](const C& c) { return c.result->D12.error; }},
      {"t_cut_D12", "its cut-off time", +[](const C& c) { return c.result->D12.t_cut; }},
      MethodColumn<C>("D_NAME", "the species' self-diffusion coefficient", +[](const C& c) { return species_D(c).value; })
          .per(ColumnSpan::species),
      MethodColumn<C>("D_NAME_error", "its standard error", +[](const C& c) { return species_D(c).error; })
          .per(ColumnSpan::species)
          .beside_previous(),
      {"eta", "the mixture's shear viscosity", +[](const C& c) { return c.result->eta.value; }},
      {"eta_error", "its standard error", +[](const C& c) { return c.result->eta.error; }},
      {"t_cut_eta", "its cut-off time", +[](const C& c) { return c.result->eta.t_cut; }},
      {"kappa", "the heat conductivity at zero diffusion flux", +[](const C& c) { return c.result->kappa.value; }},
      {"kappa_error", "its standard error", +[](const C& c) { return c.result->kappa.error; }},
      {"t_cut_kappa", "its cut-off time", +[](const C& c) { return c.result->kappa.t_cut; }},
      {"energy_per_current", "L_QJ/L_JJ: the energy the diffusion current carries besides heat",
       +[](const C& c) { return c.result->energy_per_current; }},
      {"T_measured", "the measured temperature", +[](const C& c) { return c.result->run.temperature; }},
      {"PV_pot", "potential part of PV/N", +[](const C& c) { return c.result->PV_pot; }},
      {"PV_pot_error", "its standard error", +[](const C& c) { return c.result->PV_pot_error; }},
      {"energy_drift", "relative energy drift", +[](const C& c) { return c.result->run.energy_drift; }},
      {"steps", "steps run", +[](const C& c) { return c.result->run.steps; }},
      {"status", "the worst of the coefficients' statuses", +[](const C& c) { return c.result->run.status; }},
  };
}

}  // namespace

const Method<GreenKuboOptions, BinaryColumnCell>& green_kubo_binary_method() {
  static const Method<GreenKuboOptions, BinaryColumnCell> m{
      "green_kubo_binary", "a two-species mixture by Green-Kubo: Maxwell-Stefan D12, eta, kappa, each species' D",
      green_kubo_method().description.options, binary_method_columns(), "ktc-md-transport binary"};
  return m;
}

std::vector<NamedValue> binary_columns(const BinaryGreenKuboResult& r, const std::string& A, const std::string& B) {
  return named_values(green_kubo_binary_method().columns, {A, B}, [&r](int i, int) { return BinaryColumnCell{&r, i}; });
}

}  // namespace ktc
