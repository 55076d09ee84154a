// The compiled part of the Python package `ktc` (docs/python.md): the library's entry points over
// flat float64 arrays, the GIL released while they compute (on a worker thread, so that Ctrl-C
// reaches them: `interruptible`) and the elements shared among threads. Broadcasting, shapes,
// dtypes, the type and integer rules, names and warnings are the pure-Python layer's
// (ktc/__init__.py); every range check is the library's.
#include <ktc/bird/bird.hpp>
#include <ktc/bird/bird_method.hpp>
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/bird/chi_table.hpp>
#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/cross_section_cache.hpp>
#include <ktc/potential/unit_scales.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/dilute/dilute_methods.hpp>
#include <ktc/dense/enskog.hpp>
#include <ktc/dense/enskog_mixture.hpp>
#include <ktc/core/error.hpp>
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/md/heat_flow.hpp>
#include <ktc/core/interrupt.hpp>
#include <ktc/md/lammps/lammps.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/scattering.hpp>
#include <ktc/core/seeds.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/core/suggest.hpp>
#include <ktc/potential/tabulated_potential.hpp>
#include <ktc/version.hpp>
#include <ktc/dilute/virial.hpp>
#include <ktc/sph/viscosity_fit.hpp>

#include "binding_support.hpp"
#include "interruptible.hpp"
#include "method_binding.hpp"

#include <pybind11/numpy.h>
#include <ktc/core/si_units.hpp>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <csignal>
#include <functional>
#include <future>
#include <memory>
#include <map>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

using namespace ktcpy;


/// The n elements' results element(i) (on for_each_element's threads) as the columns of `method`:
/// each column's values are its getter's (ktcpy::column_code).
template <class O, class R, class F>
py::dict described_elements(const ktc::Method<O, R>& method, std::size_t n, int threads, F&& element) {
  return to_dict(for_each_element(n, threads, method.column_names(), [&](std::size_t i, Columns& c) {
    const R r = element(i);
    for (const auto& col : method.columns) c.at(col.name)[i] = ktcpy::column_code(col, r);
  }));
}

/// χ(E, b): ktc::deflection_method()'s options from `opt`, its columns.
py::dict deflection(const ktc::Potential& p, const Array& E, const Array& b, const py::dict& opt, int threads) {
  const std::vector<double> e = to_vector(E), bb = to_vector(b);
  if (e.size() != bb.size()) throw ktc::InvalidArgument("deflection", "b", std::to_string(bb.size()), "must match E");
  const auto& method = ktc::deflection_method();
  ktc::ScatteringOptions o;
  apply_method_options(method, opt, o);
  return described_elements(method, e.size(), threads,
                            [&](std::size_t i) { return ktc::deflection(p, e[i], bb[i], o); });
}

/// Q^(l)(E): ktc::cross_section_method()'s options from `opt`, its columns.
py::dict cross_section(const ktc::Potential& p, const Array& E, int l, const py::dict& opt, int threads) {
  const std::vector<double> e = to_vector(E);
  const auto& method = ktc::cross_section_method();
  ktc::CrossSectionOptions o;
  apply_method_options(method, opt, o);
  return described_elements(method, e.size(), threads,
                            [&](std::size_t i) { return ktc::cross_section(p, e[i], l, o); });
}

/// Ω^(l,s)(T): ktc::omega_method()'s options from `opt`, its columns.
py::dict omega(const ktc::Potential& p, const Array& T, int l, int s, const py::dict& opt, int threads) {
  const std::vector<double> t = to_vector(T);
  const auto& method = ktc::omega_method();
  ktc::CollisionOptions o;
  apply_method_options(method, opt, o);
  return described_elements(method, t.size(), threads,
                            [&](std::size_t i) { return ktc::collision_integral(p, t[i], l, s, o); });
}

/// η, κ and n·D at `order` (0: converged) at every T through the library's transport_at_order, as
/// ktc-viscosity: many temperatures share one cross-section table (on `threads`), one T takes the
/// direct path (order 1: first_order_transport, the app's default path, so the digits are its).
/// ktc::transport_method()'s options from `opt`, its columns.
py::dict transport(const ktc::Potential& p, const Array& T, int order, const py::dict& opt, int threads) {
  const std::vector<double> t = to_vector(T);
  const auto& method = ktc::transport_method();
  ktc::TransportOptions o;
  o.sonine.order = order;
  apply_method_options(method, opt, o);
  o.collision.threads = threads;
  // its check, also at order 1 (unused there), as ktc-viscosity --order-tol
  ktc::require_positive("sonine_transport", "tol", o.sonine.order_tol);
  std::vector<ktc::SonineOrderResult> r;
  if (!t.empty()) r = interruptible([&] { return ktc::transport_at_order(p, t, o.sonine, o.collision); });
  Columns c = columns(t.size(), method.column_names());
  for (std::size_t i = 0; i < r.size(); ++i)
    for (const auto& col : method.columns) c.at(col.name)[i] = ktcpy::column_code(col, r[i]);
  return to_dict(c);
}

/// B2(T), B3(T): ktc::virial_method()'s options from `opt`, its columns.
py::dict virial(const ktc::Potential& p, const Array& T, const py::dict& opt, int threads) {
  const std::vector<double> t = to_vector(T);
  const auto& method = ktc::virial_method();
  ktc::VirialOptions o;
  apply_method_options(method, opt, o);
  return described_elements(method, t.size(), threads,
                            [&](std::size_t i) { return ktc::virial_coefficients(p, t[i], o); });
}


/// The χ table of ktc-bird for these temperatures (energies 1e-4 min T … 40 max T), built on `threads`.
std::unique_ptr<ktc::ChiTable> bird_table(const ktc::Potential& p, const std::vector<double>& t, double boltzmann,
                                          ktc::ChiTableOptions to, int threads) {
  const auto [lo, hi] = std::minmax_element(t.begin(), t.end());
  to.threads = threads;
  return interruptible([&] { return std::make_unique<ktc::ChiTable>(ktc::bird_chi_table(p, *lo, *hi, boltzmann, to)); });
}

/// Bird's chain at each T: ktc::bird_equilibrium_method()'s options from `opt`, its columns (element i
/// uses the seed of state point i).
py::dict bird_equilibrium(const ktc::Potential& p, const Array& T, const py::dict& opt, int threads) {
  const std::vector<double> t = to_vector(T);
  const auto& method = ktc::bird_equilibrium_method();
  ktc::BirdEquilibriumMethodOptions o;
  apply_method_options(method, opt, o);
  if (t.empty()) return to_dict(columns(0, method.column_names()));
  const std::unique_ptr<ktc::ChiTable> table = bird_table(p, t, o.estimator.boltzmann, o.chi_table, threads);
  return described_elements(method, t.size(), threads, [&](std::size_t i) {
    ktc::BirdOptions b = o.estimator;
    b.seed = ktc::state_point_seed(o.estimator.seed, i);
    return ktc::bird_equilibrium(*table, t[i], b);
  });
}

/// Bird's homogeneous shear at each (T, rate): ktc::bird_shear_method()'s options from `opt`, its
/// columns (element i uses the seed of state point i).
py::dict bird_shear(const ktc::Potential& p, const Array& T, const Array& rate, const py::dict& opt, int threads) {
  const std::vector<double> t = to_vector(T), g = to_vector(rate);
  const auto& method = ktc::bird_shear_method();
  ktc::BirdShearMethodOptions o;
  apply_method_options(method, opt, o);
  if (t.empty()) return to_dict(columns(0, method.column_names()));
  const std::unique_ptr<ktc::ChiTable> table = bird_table(p, t, o.estimator.bird.boltzmann, o.chi_table, threads);
  return described_elements(method, t.size(), threads, [&](std::size_t i) {
    ktc::BirdShearOptions so = o.estimator;
    so.bird.seed = ktc::state_point_seed(o.estimator.bird.seed, i);
    return ktc::bird_shear(*table, t[i], g[i], so);
  });
}

py::list catalogue() {
  py::list out;
  for (const auto& e : ktc::potential_catalogue()) {
    py::dict d;
    py::list keys;
    py::dict key_help;
    for (const auto& k : e.keys) keys.append(k.name), key_help[py::str(k.name)] = k.help;
    d["name"] = e.name, d["aliases"] = e.aliases, d["keys"] = keys, d["key_help"] = key_help, d["description"] = e.description;
    d["default_dim"] = e.default_dim == 0 ? py::object(py::none()) : py::object(py::int_(e.default_dim));
    d["soft"] = e.soft;
    out.append(d);
  }
  return out;
}

/// f(r) elementwise over an array of any shape (the shape kept; float64 out).
template <class F>
py::array_t<double> elementwise(const Array& r, F&& f) {
  py::array_t<double> out(std::vector<py::ssize_t>(r.shape(), r.shape() + r.ndim()));
  const double* in = r.data();
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < r.size(); ++i) o[i] = f(in[i]);
  return out;
}

/// f at a radius from the caller: the potential types take r ≥ 0 as given (their hot path), so the
/// boundary checks it — NaN in, NaN out; a negative r is refused.
template <class F>
auto at_radius(const char* name, F f) {
  return [name, f](double r) {
    if (std::isnan(r)) return r;
    if (r < 0) throw ktc::InvalidArgument(std::string("Potential.") + name, "r", ktc::format_value(r), "must be >= 0");
    return f(r);
  };
}

void bind_potential(py::module_& m) {
  py::class_<ktc::Potential>(m, "Potential", "A ktc pair potential (see ktc.potential).")
      .def("phi", [](const ktc::Potential& p, const Array& r) { return elementwise(r, at_radius("phi", [&](double x) { return p.phi(x); })); },
           py::arg("r"), "φ(r), elementwise over an array (NaN gives NaN; r < 0 is a ValueError)")
      .def("dphi", [](const ktc::Potential& p, const Array& r) { return elementwise(r, at_radius("dphi", [&](double x) { return p.dphi(x); })); },
           py::arg("r"), "φ′(r), elementwise over an array (NaN gives NaN; r < 0 is a ValueError)")
      .def_property_readonly("range", &ktc::Potential::range)
      .def_property_readonly("phi0", &ktc::Potential::phi0)
      .def_property_readonly("core", &ktc::Potential::core)
      .def_property_readonly("dim", &ktc::Potential::dim)
      .def_property_readonly("spec", &ktc::Potential::spec)
      .def("__repr__", [](const ktc::Potential& p) { return "ktc.potential('" + p.spec() + "')"; });
  m.def("parse_potential", &ktc::parse_potential, py::arg("spec"), py::arg("default_dim") = 2);
  m.def("tabulated_potential", [](const Array& r, const Array& phi, int dim) {
    ktc::TabulatedPotentialInfo info;
    const ktc::Potential p = ktc::tabulated_potential(to_vector(r), to_vector(phi), dim, &info);
    py::dict d;
    d["interpolation_error"] = info.interpolation_error, d["max_phi"] = info.max_phi, d["points"] = info.points;
    d["uniform"] = info.uniform, d["chebyshev_degree"] = info.chebyshev_degree;
    return py::make_tuple(p, d);
  }, py::arg("r"), py::arg("phi"), py::arg("dim"));
  m.def("catalogue", &catalogue);
}

}  // namespace

void bind_dense(py::module_& m);     // ktc_md.cpp: the MD functions, Enskog
void bind_defaults(py::module_& m);  // ktc_defaults.cpp: ktc._ktc.defaults()
void bind_mixture(py::module_& m);   // ktc_mixture.cpp: ktc._ktc.mixture(), mixture_transport()
void bind_export(py::module_& m);    // ktc_export.cpp: ktc._ktc.export(), export_formats()
void bind_sph(py::module_& m);       // ktc_sph.cpp: ktc._ktc.sph_dilute()

namespace {

/// ktc's exceptions as Python's: Error (RuntimeError), InvalidArgument (ValueError), Interrupted
/// (KeyboardInterrupt); and the messages and rules the Python layer's own checks use.
void bind_errors(py::module_& m) {
  // Translators are tried last-registered first: the base class goes first.
  py::register_exception<ktc::Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<ktc::InvalidArgument>(m, "InvalidArgument", PyExc_ValueError);
  // ... whose message names an options field by its keyword ("opt.t_max" → "t_max"; ktc::option_key).
  static PyObject* const invalid_argument = py::object(m.attr("InvalidArgument")).release().ptr();  // lives as long as the module
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const ktc::InvalidArgument& x) {
      PyErr_SetString(invalid_argument, x.spelled(ktc::option_key).what());
    }
  });
  // Stopped by a request (Ctrl-C seen by `interruptible`, or any other): KeyboardInterrupt.
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const ktc::Interrupted& x) {
      PyErr_SetString(PyExc_KeyboardInterrupt, x.what());
    }
  });
  m.def("invalid_argument_message", [](const std::string& function, const std::string& argument, const std::string& value,
                                       const std::string& why) {
    return std::string(ktc::InvalidArgument(function, argument, value, why).what());
  }, py::arg("function"), py::arg("argument"), py::arg("value"), py::arg("why"),
        "ktc's message for a refused argument (the Python layer's type and integer rules use it)");
  m.def("match_word", &ktc::match_word, py::arg("word"), py::arg("candidates"),
        "the index of `word` among `candidates` (exact, else the one equal but for case), or None (ktc/core/suggest.hpp)");
  m.def("did_you_mean", &ktc::did_you_mean, py::arg("word"), py::arg("candidates"), py::arg("quoted") = true,
        "'did you mean \"x\"?' for the candidates close to `word`, or '' (ktc/core/suggest.hpp)");
  m.def("unknown_word_reason", &ktc::unknown_word_reason, py::arg("word"), py::arg("candidates"),
        "'must be one of a, b; did you mean \"b\"?' (ktc/core/suggest.hpp)");
  m.def("check_unit_scales", [](const ktc::Potential& p, double k_B, double mass) {
    if (const auto u = ktc::unit_system_of(k_B)) ktc::check_unit_scales(p, *u, mass);  // a mass of 0: not given
  });
  m.def("unit_systems", [] {
    return std::vector<std::string>{ktc::to_string(ktc::UnitSystem::reduced), ktc::to_string(ktc::UnitSystem::si)};
  }, "the names of units= (ktc/core/si_units.hpp)");
  m.def("default_threads", &ktc::default_threads, "the library's default thread count (every core)");
  m.def("validate_threads", [](int threads) { ktc::validate_threads("threads", threads); return threads; },
        py::arg("threads"), "the library's rule for a thread count (1 … ktc::max_threads), InvalidArgument otherwise");
}

/// The dilute gas: scattering, Chapman–Enskog, virials, the paper's formula and its refit, Bird.
void bind_dilute(py::module_& m) {
  // Each takes its description's options as a dict by key (ktc/dilute/dilute_methods.hpp).
  m.def("deflection", &deflection, py::arg("pot"), py::arg("E"), py::arg("b"), py::arg("options"), py::arg("threads"));
  m.def("cross_section", &cross_section, py::arg("pot"), py::arg("E"), py::arg("l"), py::arg("options"),
        py::arg("threads"));
  m.def("omega", &omega, py::arg("pot"), py::arg("T"), py::arg("l"), py::arg("s"), py::arg("options"),
        py::arg("threads"));
  m.def("transport", &transport, py::arg("pot"), py::arg("T"), py::arg("order"), py::arg("options"), py::arg("threads"));
  m.def("virial", &virial, py::arg("pot"), py::arg("T"), py::arg("options"), py::arg("threads"));
  m.def("interpolation_formula", [](const Array& T, double h, double mass) {
    return elementwise(T, [&](double t) { return ktc::eta_interpolation(t, h, ktc::paper_fit_a, ktc::paper_fit_c, mass); });
  }, py::arg("T"), py::arg("h") = 1.0, py::arg("m") = 1.0);
  // Bird's (ktc/bird/bird_method.hpp): the χ table's tolerance among them, as rtol.
  m.def("bird_equilibrium", &bird_equilibrium, py::arg("pot"), py::arg("T"), py::arg("options"), py::arg("threads"));
  m.def("bird_shear", &bird_shear, py::arg("pot"), py::arg("T"), py::arg("rate"), py::arg("options"),
        py::arg("threads"));
  m.def(
      "refit",
      [](const Array& T, const Array& eta, double h) {
        const ktc::ViscosityRefitResult f = ktc::refit_eta_interpolation(to_vector(T), to_vector(eta), h);
        py::dict d;
        d["a"] = f.a, d["c"] = f.c, d["rms_log_residual"] = f.rms_log_residual,
        d["max_rel_residual"] = f.max_rel_residual;
        d["T_min"] = f.T_min, d["T_max"] = f.T_max, d["points"] = f.points,
        d["status"] = std::string(ktc::to_string(f.status));
        return d;
      },
      py::arg("T"), py::arg("eta"), py::arg("h") = 1.0);
  m.def("limits", [](const ktc::Potential& p) {
    const ktc::ViscosityLimits l = ktc::viscosity_limits(p);
    py::dict d;
    d["cold"] = l.cold, d["hot"] = l.hot, d["hot_error"] = l.hot_error;
    return d;
  });
}


/// The library's spellings the results' codes index: status_names, stop_names (stop_code's order).
void bind_names(py::module_& m) {
  py::list names;
  for (int k = 0; k <= static_cast<int>(ktc::Status::last); ++k) names.append(ktc::to_string(static_cast<ktc::Status>(k)));
  m.attr("status_names") = names;
  m.attr("stop_names") = ktc::stop_names();
}

}  // namespace

PYBIND11_MODULE(_ktc, m) {
  m.doc() = "ktc's compiled core; use the package `ktc` (docs/python.md).";
  bind_errors(m);
  bind_potential(m);
  bind_dilute(m);
  bind_dense(m);
  bind_names(m);
  bind_defaults(m);
  bind_mixture(m);
  bind_export(m);
  bind_sph(m);
  m.def("cache_info", [] {
    using namespace pybind11::literals;
    const ktc::CrossSectionCacheStats c = ktc::cross_section_cache_stats();
    return py::dict("hits"_a = c.hits, "misses"_a = c.misses, "tables"_a = c.tables, "bytes"_a = c.bytes,
                    "capacity"_a = c.capacity);
  });
  m.def("clear_cache", &ktc::clear_cross_section_cache);
  m.def("set_cache_capacity", &ktc::set_cross_section_cache_capacity, py::arg("bytes"));
  m.attr("__version__") = ktc::version_string;
  m.attr("boltzmann_si") = ktc::boltzmann_si;  // ktc.k_B, ktc.u: the library's constants (ktc/core/si_units.hpp)
  m.attr("atomic_mass_unit_si") = ktc::atomic_mass_unit_si;
}
