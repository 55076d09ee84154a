// ktc._ktc.export() and export_formats(): the library's exports (ktc/export/export.hpp) — the same
// formats, fits, errors and refusals as ktc-export — returned as the files' texts and the fits'
// reports, and written (whole or not at all) when an output path is given.
#include "interruptible.hpp"
#include "tolerances.hpp"

#include <ktc/export/export.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/core/si_units.hpp>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

py::dict fit_dict(const ktc::FitReport& f) {
  return py::dict("quantity"_a = f.quantity, "form"_a = ktc::to_string(f.fit.form), "rule"_a = ktc::fit_rule(f.fit.form),
                  "coefficients"_a = f.fit.coefficients, "max_rel_error"_a = f.fit.max_rel_error,
                  "T_at_max_error"_a = f.fit.T_at_max_error, "T_min"_a = f.fit.T_min, "T_max"_a = f.fit.T_max,
                  "points"_a = f.fit.points, "checked"_a = f.fit.checked_points, "note"_a = f.note);
}

/// The export as Python sees it, written to `output` first when one is given.
py::dict result(const ktc::Export& e, const std::string& output) {
  if (!output.empty()) ktc::write_export(e, output);
  py::dict files;
  for (const auto& f : e.files) files[py::str(f.suffix)] = f.text;
  py::list fits;
  for (const auto& f : e.fits) fits.append(fit_dict(f));
  return py::dict("format"_a = e.format, "files"_a = files, "fits"_a = fits);
}

/// The export of `format` for the potential at the temperatures T.
py::dict export_transport(const std::string& format, const ktc::Potential& p, const std::vector<double>& T, int order,
                          double tol, double rtol, double mass, long max_evaluations, double fit_tol,
                          int coefficients, double T_ref, const std::string& name, const std::string& output, bool si,
                          int threads) {
  const ktc::ExportFormatInfo& info = ktc::find_export_format(format);
  ktc::validate_threads("export", threads);
  const ktc::SonineOrderOptions so = ktcpy::order_options(order, tol);
  const ktc::CollisionOptions o =
      ktcpy::collision_options(rtol, mass, si ? ktc::boltzmann_si : 1.0, max_evaluations, threads);
  ktc::ExportOptions eo;
  eo.rel_tol = fit_tol, eo.coefficients = coefficients, eo.T_ref = T_ref, eo.name = name;
  ktc::check_export_request(info, eo, p.dim(), si, T.size());  // before anything is computed
  const ktc::TransportData data = ktcpy::interruptible(
      [&] { return ktc::compute_transport_data(p, T, info.needs, so, o, si, info.checked_between); });
  eo.command = "ktc.export('" + format + "', '" + p.spec() + "', ...)";
  return result(ktc::export_transport(info.name, data, eo), output);
}

/// The same for a mixture (its species carry their masses): ktc.export("cantera", mix, T, ...).
py::dict export_mixture(const std::string& format, const ktc::Mixture& mix, const std::vector<double>& T, int order,
                        double tol, double rtol, long max_evaluations, double fit_tol, int coefficients,
                        const std::string& output, bool si, int threads) {
  ktc::validate_threads("export", threads);
  const ktc::ExportFormatInfo& info = ktc::find_export_format(format);
  ktc::require_mixture_form(info);
  const ktc::SonineOrderOptions so = ktcpy::order_options(order, tol);
  const ktc::CollisionOptions o =
      ktcpy::collision_options(rtol, 1.0, si ? ktc::boltzmann_si : 1.0, max_evaluations, threads);
  {
    ktc::ExportOptions early;
    early.rel_tol = fit_tol, early.coefficients = coefficients;
    ktc::check_export_request(info, early, mix.dim(), si, T.size());
  }
  const ktc::MixtureTransportData data =
      ktcpy::interruptible([&] { return ktc::compute_mixture_transport_data(mix, T, so, o, si); });
  ktc::ExportOptions eo;
  eo.rel_tol = fit_tol, eo.coefficients = coefficients;
  eo.command = "ktc.export('" + format + "', <mixture>, ...)";
  return result(ktc::export_mixture(format, data, eo), output);
}

}  // namespace

void bind_export(py::module_& m) {
  m.def("export", &export_transport, py::arg("format"), py::arg("pot"), py::arg("T"), py::arg("order"), py::arg("tol"),
        py::arg("rtol"), py::arg("mass"), py::arg("max_evaluations"), py::arg("fit_tol"),
        py::arg("coefficients"), py::arg("T_ref"), py::arg("name"), py::arg("output"), py::arg("si"), py::arg("threads"));
  m.def("export_mixture", &export_mixture, py::arg("format"), py::arg("mix"), py::arg("T"), py::arg("order"), py::arg("tol"),
        py::arg("rtol"), py::arg("max_evaluations"), py::arg("fit_tol"), py::arg("coefficients"), py::arg("output"),
        py::arg("si"), py::arg("threads"));
  m.def("export_formats", [] {
    py::list l;
    for (const auto& f : ktc::export_formats()) l.append(py::make_tuple(f.name, f.description));
    return l;
  });
}
