// The mixtures' and the exports' descriptions (ktc/mixture/mixture_method.hpp,
// ktc/dense/enskog_mixture_method.hpp, ktc/export/export_method.hpp): their templated columns are
// what a real two-species result produces — every name one template's, every template produced,
// each value the result's own — and their options' defaults are the options structs'.
#include <ktc/core/method_columns.hpp>
#include <ktc/dense/enskog_mixture_columns.hpp>
#include <ktc/dense/enskog_mixture_method.hpp>
#include <ktc/export/export_method.hpp>
#include <ktc/mixture/mixture_method.hpp>
#include <ktc/mixture/mixture_spec.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace ktc;

namespace {

/// Every name each column of `columns` stands for among `names` (status and words included).
template <class R>
std::map<std::string, std::string> expanded(const std::vector<MethodColumn<R>>& columns, const std::vector<std::string>& names) {
  std::map<std::string, std::string> out;  // name → its template
  for (const auto& c : columns)
    for (const auto& [i, j] : span_indices(c.span, static_cast<int>(names.size())))
      CHECK(out.emplace(column_name(c.name, c.span, names, i, j), c.name).second);  // no two templates give one name
  return out;
}

std::map<std::string, double> by_name(const std::vector<NamedValue>& values) {
  std::map<std::string, double> out;
  for (const NamedValue& v : values) CHECK(out.emplace(v.name, v.value).second);
  return out;
}

/// Every produced name is exactly one template's, and every template but those in `absent` is
/// produced.
template <class R>
void check_templates(const std::vector<MethodColumn<R>>& columns, const std::vector<std::string>& names,
                     const std::vector<NamedValue>& produced, const std::set<std::string>& absent) {
  const std::map<std::string, std::string> all = expanded(columns, names);
  std::set<std::string> used;
  for (const NamedValue& v : produced) {
    INFO(v.name);
    REQUIRE(all.count(v.name) == 1);
    used.insert(all.at(v.name));
  }
  for (const auto& c : columns) CHECK((used.count(c.name) == 1) != (absent.count(c.name) == 1));
}

template <class O, class R>
bool unique_keys(const Method<O, R>& m) {
  std::set<std::string> keys;
  for (const auto& o : m.options)
    if (!keys.insert(o.key).second) return false;
  return true;
}

}  // namespace

TEST_CASE("templated columns: a template's names for each span", "[method][mixture]") {
  const std::vector<std::string> n{"He", "Ar", "Xe"};
  CHECK(column_name("x_NAME", ColumnSpan::species, n, 1, 0) == "x_Ar");
  CHECK(column_name("nD_A_B_error", ColumnSpan::pairs, n, 0, 2) == "nD_He_Xe_error");
  CHECK(column_name("eta", ColumnSpan::one, n, 2, 1) == "eta");
  CHECK(span_indices(ColumnSpan::pairs, 3) == std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {1, 2}});
  CHECK(span_indices(ColumnSpan::ordered_pairs, 2) == std::vector<std::pair<int, int>>{{0, 1}, {1, 0}});
  CHECK(span_indices(ColumnSpan::all_pairs, 2) == std::vector<std::pair<int, int>>{{0, 0}, {0, 1}, {1, 1}});
  CHECK(span_indices(ColumnSpan::binary, 3).empty());
  CHECK(span_indices(ColumnSpan::species, 3).size() == 3);
}

TEST_CASE("mixture_transport's description: its templates are what a two-species result produces", "[method][mixture]") {
  const Mixture mix = parse_mixture({"He=hard-disk;m=4", "Ar=hard-disk:sigma=1.4;m=40"}, {}, "lorentz-berthelot");
  SonineOrderOptions so;
  so.order = 2;
  const MixtureCoefficientsResult v = mixture_transport(mix, {2.0}, {{0.3, 0.7}}, so).at(0);
  const auto& columns = mixture_transport_method().columns;
  const std::vector<std::string> names{"He", "Ar"};
  check_templates(columns, names, mixture_columns(mix, v), {"status", "D_A_B", "D_A_B_error"});
  MixtureColumnOptions at_p;
  at_p.pressure = 0.25, at_p.boltzmann = 1.5;
  const std::vector<NamedValue> produced = mixture_columns(mix, v, at_p);
  check_templates(columns, names, produced, {"status"});
  // each value the result's own (S × S tables at i·2 + j)
  const std::map<std::string, double> c = by_name(produced);
  CHECK(c.at("x_Ar") == 0.7);
  CHECK(c.at("eta") == v.eta.value);
  CHECK(c.at("kappa_prime_error") == v.kappa_prime.error);
  CHECK(c.at("nD_He_Ar") == v.binary_diffusion[1].value);
  CHECK(c.at("D_He_Ar") == Approx(v.binary_diffusion[1].value * 1.5 * 2.0 / 0.25).epsilon(1e-15));
  CHECK(c.at("fick_Ar_He") == v.fick_diffusion[2].value);
  CHECK(c.at("DT_Ar_error") == v.thermal_diffusion[1].error);
  CHECK(c.at("kT_He") == v.thermal_diffusion_ratio[0].value);
  CHECK(c.at("alphaT_He_Ar") == Approx(v.thermal_diffusion_ratio[0].value / (0.3 * 0.7)).epsilon(1e-15));
  CHECK(c.at("nD_order") == v.binary_diffusion[1].order);
  CHECK(c.at("evaluations") == static_cast<double>(v.evaluations));
  // three species: no alphaT, every pair's nD then D in turn
  const Mixture three = parse_mixture({"A=hard-disk", "B=hard-disk:sigma=2", "C=hard-disk:sigma=3"}, {}, "lorentz-berthelot");
  const MixtureCoefficientsResult w = mixture_transport(three, {1.0}, {{0.2, 0.3, 0.5}}, so).at(0);
  check_templates(columns, {"A", "B", "C"}, mixture_columns(three, w, at_p), {"status", "alphaT_A_B", "alphaT_A_B_error"});
}

TEST_CASE("enskog_mixture_transport's description: its templates are what a two-species result produces", "[method][enskog]") {
  const HardMixtureTransportResult r = enskog_mixture_transport(2, {1, 1.5}, {1, 2}, {0.1, 0.1}, 1.0, 2);
  const EnskogMixtureColumns row = enskog_mixture_columns(r, {"A", "B"}, 2);
  check_templates(enskog_mixture_method().columns, {"A", "B"}, row.values, {"status"});
  const std::map<std::string, double> c = by_name(row.values);
  CHECK(c.at("kappa") == r.kappa.value.at(1));
  CHECK(c.at("K_kappa_B") == r.K_kappa[1]);
  CHECK(c.at("chi_A_B") == r.chi[1]);
  CHECK(c.at("Dratio_B_B") == r.diffusion_ratio[3]);
  CHECK(c.at("eta_order") == 2);
}

TEST_CASE("the mixtures' and exports' option defaults are their options structs'", "[method][mixture][export]") {
  const auto& m = mixture_transport_method();
  const MixtureTransportOptions mo;
  CHECK(option_value(*m.option("max_order"), mo) == SonineOrderOptions{}.max_order);
  CHECK(option_value(*m.option("tol"), mo) == SonineOrderOptions{}.order_tol);
  CHECK(option_value(*m.option("rtol"), mo) == CollisionOptions{}.rel_tol);
  CHECK(option_value(*m.option("k_B"), mo) == CollisionOptions{}.boltzmann);
  CHECK(option_value(*m.option("max_evaluations"), mo) == static_cast<double>(CollisionOptions{}.max_evaluations));
  CHECK(m.option("tol")->app_option == "--order-tol");
  CHECK(m.option("k_B")->common);
  // Enskog's: the dilute mixture's order and test (ktc-mixture --enskog takes them as one)
  const auto& e = enskog_mixture_method();
  const EnskogMixtureOptions eo;
  CHECK(option_value(*e.option("order"), eo) == SonineOrderOptions{}.order);
  CHECK(option_value(*e.option("tol"), eo) == option_value(*m.option("tol"), mo));
  CHECK(option_value(*e.option("k_B"), eo) == option_value(*m.option("k_B"), mo));
  const auto& x = export_method();
  const ExportMethodOptions xo;
  CHECK(xo.sonine.order == default_export_order);
  CHECK(option_value(*x.option("fit_tol"), xo) == default_fit_tolerance);
  CHECK(option_value(*x.option("coefficients"), xo) == ExportOptions{}.coefficients);
  CHECK(option_value(*x.option("T_ref"), xo) == ExportOptions{}.T_ref);
  CHECK(option_value(*x.option("rtol"), xo) == CollisionOptions{}.rel_tol);
  CHECK(option_value(*x.option("m"), xo) == CollisionOptions{}.mass);
  ExportMethodOptions copy = xo;
  CHECK(std::get<std::function<std::string&(ExportMethodOptions&)>>(x.option("name")->ref)(copy) == ExportOptions{}.name);
  CHECK(x.option("name")->kind == OptionKind::text);
  CHECK(unique_keys(m));
  CHECK(unique_keys(e));
  CHECK(unique_keys(x));
}

TEST_CASE("export's description: the fits' report, one row per fit", "[method][export]") {
  const auto& x = export_method();
  CHECK(x.column_names() == std::vector<std::string>{"quantity", "form", "coefficients", "max_rel_error", "T_at_max_error",
                                                     "T_min", "T_max", "points", "checked", "tolerance"});
  FitReport f;
  f.quantity = "eta", f.fit.form = FitForm::sutherland, f.fit.coefficients = {1, 2}, f.fit.points = 5;
  const ExportReportRow row{&f, 1e-3};
  for (const auto& c : x.columns) {
    if (c.name == "quantity") CHECK(std::string(std::get<const char* (*)(const ExportReportRow&)>(c.get)(row)) == "eta");
    if (c.name == "form") CHECK(std::string(std::get<const char* (*)(const ExportReportRow&)>(c.get)(row)) == c.words.at(2));
    if (c.name == "coefficients") CHECK(std::get<long (*)(const ExportReportRow&)>(c.get)(row) == 2);
    if (c.name == "tolerance") CHECK(std::get<double (*)(const ExportReportRow&)>(c.get)(row) == 1e-3);
  }
}
