// ktc._ktc.export() and export_formats(): the library's exports (ktc/export/export.hpp) — the same
// formats, fits, errors and refusals as ktc-export — returned as the files' texts and the fits'
// reports, and written (whole or not at all) when an output path is given.
#include "interruptible.hpp"
#include "method_binding.hpp"

#include <ktc/export/export.hpp>
#include <ktc/export/export_method.hpp>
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

/// The options of ktc::export_method() from `options` (the Python keywords rtol, m, max_evaluations,
/// tol, fit_tol, coefficients, T_ref, name), with the order written by hand (0: converged; the
/// description's file comment says why), the units' k_B and the threads.
ktc::ExportMethodOptions export_options(int order, const py::dict& options, bool si, int threads) {
  ktc::ExportMethodOptions m;
  ktcpy::apply_method_options(ktc::export_method(), options, m);
  m.sonine.order = order;
  m.collision.boltzmann = si ? ktc::boltzmann_si : 1.0, m.collision.threads = threads;
  return m;
}

/// The export of `format` for the potential at the temperatures T.
py::dict export_transport(const std::string& format, const ktc::Potential& p, const std::vector<double>& T, int order,
                          const py::dict& options, const std::string& output, bool si, int threads) {
  const ktc::ExportFormatInfo& info = ktc::find_export_format(format);
  ktc::validate_threads("export", threads);
  ktc::ExportMethodOptions m = export_options(order, options, si, threads);
  ktc::check_export_request(info, m.fit, p.dim(), si, T.size());  // before anything is computed
  const ktc::TransportData data = ktcpy::interruptible(
      [&] { return ktc::compute_transport_data(p, T, info.needs, m.sonine, m.collision, si, info.checked_between); });
  m.fit.command = "ktc.export('" + format + "', '" + p.spec() + "', ...)";
  return result(ktc::export_transport(info.name, data, m.fit), output);
}

/// The same for a mixture (its species carry their masses; `options` holds no m, T_ref or name):
/// ktc.export("cantera", mix, T, ...).
py::dict export_mixture(const std::string& format, const ktc::Mixture& mix, const std::vector<double>& T, int order,
                        const py::dict& options, const std::string& output, bool si, int threads) {
  ktc::validate_threads("export", threads);
  const ktc::ExportFormatInfo& info = ktc::find_export_format(format);
  ktc::require_mixture_form(info);
  ktc::ExportMethodOptions m = export_options(order, options, si, threads);
  ktc::check_export_request(info, m.fit, mix.dim(), si, T.size());
  const ktc::MixtureTransportData data =
      ktcpy::interruptible([&] { return ktc::compute_mixture_transport_data(mix, T, m.sonine, m.collision, si); });
  m.fit.command = "ktc.export('" + format + "', <mixture>, ...)";
  return result(ktc::export_mixture(format, data, m.fit), output);
}

}  // namespace

void bind_export(py::module_& m) {
  m.def("export", &export_transport, py::arg("format"), py::arg("pot"), py::arg("T"), py::arg("order"), py::arg("options"),
        py::arg("output"), py::arg("si"), py::arg("threads"));
  m.def("export_mixture", &export_mixture, py::arg("format"), py::arg("mix"), py::arg("T"), py::arg("order"),
        py::arg("options"), py::arg("output"), py::arg("si"), py::arg("threads"));
  m.def("export_formats", [] {
    py::list l;
    for (const auto& f : ktc::export_formats()) l.append(py::make_tuple(f.name, f.description));
    return l;
  });
}
