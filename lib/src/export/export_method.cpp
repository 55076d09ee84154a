// The exports described once: see ktc/export/export_method.hpp.
#include <ktc/export/export_method.hpp>

namespace ktc {
namespace {

/// Every fit form's name, in the order of FitForm (the form column's words).
std::vector<std::string> fit_form_names() {
  std::vector<std::string> out;
  for (int f = 0; f <= static_cast<int>(FitForm::last); ++f) out.emplace_back(to_string(static_cast<FitForm>(f)));
  return out;
}

std::vector<MethodColumn<ExportReportRow>> report_columns() {
  using R = ExportReportRow;
  return {
      {"quantity", "the quantity fitted (eta, kappa, D, ...)", +[](const R& r) { return r.fit->quantity.c_str(); }},
      {"form", "the fit's form", +[](const R& r) { return to_string(r.fit->fit.form); }, fit_form_names()},
      {"coefficients", "its coefficients", +[](const R& r) { return static_cast<long>(r.fit->fit.coefficients.size()); }},
      {"max_rel_error", "its largest relative error against ktc's values", +[](const R& r) { return r.fit->fit.max_rel_error; }},
      {"T_at_max_error", "the temperature of that error", +[](const R& r) { return r.fit->fit.T_at_max_error; }},
      {"T_min", "the lowest temperature fitted", +[](const R& r) { return r.fit->fit.T_min; }},
      {"T_max", "the highest", +[](const R& r) { return r.fit->fit.T_max; }},
      {"points", "the temperatures fitted", +[](const R& r) { return static_cast<long>(r.fit->fit.points); }},
      {"checked", "those and the geometric midpoints between them, where the error is measured too",
       +[](const R& r) { return static_cast<long>(r.fit->fit.checked_points); }},
      {"tolerance", "the largest relative error allowed (fit_tol)", +[](const R& r) { return r.tolerance; }},
  };
}

std::vector<MethodOption<ExportMethodOptions>> export_options() {
  using O = ExportMethodOptions;
  using Co = CollisionOptions;
  using E = ExportOptions;
  return {
      MethodOption<O>("rtol", "relative error target on the computed values", OptionKind::positive, field(&O::collision, &Co::rel_tol))
          .common_option("--rtol"),
      MethodOption<O>("m", "particle mass (SI: kg; a mixture's species carry theirs)", OptionKind::positive,
                      field(&O::collision, &Co::mass))
          .common_option("--m"),
      MethodOption<O>("max_evaluations", "work budget in potential evaluations (0: unlimited)", OptionKind::whole,
                      field(&O::collision, &Co::max_evaluations))
          .common_option("--max-evaluations"),
      MethodOption<O>("tol", "agreement of successive orders for converged", OptionKind::positive,
                      field(&O::sonine, &SonineOrderOptions::order_tol))
          .app_name("--order-tol"),
      MethodOption<O>("fit_tol", "the largest relative error a fit may have against ktc's values; a fit above it is refused and nothing is written",
                      OptionKind::positive, field(&O::fit, &E::rel_tol)),
      {"coefficients", "terms of the polynomial fits, at most what the consumer reads (0: the format's, --list)", OptionKind::whole,
       field(&O::fit, &E::coefficients)},
      {"T_ref", "SPARTA's reference temperature (0: the geometric mean of the range)", OptionKind::nonnegative, field(&O::fit, &E::T_ref)},
      {"name", "the species' name in the files (a mixture's are its own)", OptionKind::text, field(&O::fit, &E::name)},
  };
}

}  // namespace

const Method<ExportMethodOptions, ExportReportRow>& export_method() {
  static const Method<ExportMethodOptions, ExportReportRow> m{
      "export",
      "the transport coefficients written in the formats of the programs that use them (ktc-export), each fit with its largest error",
      export_options(), report_columns(), "ktc-export"};
  return m;
}

}  // namespace ktc
