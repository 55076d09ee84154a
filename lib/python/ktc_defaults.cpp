// ktc._ktc.defaults(): the library's defaults by Python function and keyword. The package reads
// its signatures' defaults from here (lib/python/ktc/__init__.py), so that each default is defined
// once — in the options structs of the library — and a test (tests/python/test_ktc.py) compares
// every numeric default of the package with this table.
#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/cross_section.hpp>
#include <ktc/export/export.hpp>
#include <ktc/dilute/scattering.hpp>
#include <ktc/dilute/sonine_transport.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/md/green_kubo.hpp>
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/methods.hpp>
#include <ktc/md/heat_flow.hpp>
#include <ktc/md/lammps/lammps.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/dilute/virial.hpp>

#include "method_binding.hpp"

#include <pybind11/pybind11.h>

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

py::dict collision_defaults(const ktc::CollisionOptions& o = {}) {
  return py::dict("rtol"_a = o.rel_tol, "m"_a = o.mass, "k_B"_a = o.boltzmann, "max_evaluations"_a = o.max_evaluations);
}

/// ktc.mixture_transport's: its description's (ktc::mixture_transport_method()) and the order, written
/// by hand (0 or "converged" is not an OptionKind; ktc/mixture/mixture_method.hpp).
py::dict mixture_defaults() {
  py::dict d;
  ktcpy::add_method_defaults(ktc::mixture_transport_method(), d);
  d["order"] = ktc::MixtureTransportOptions{}.sonine.order;
  return d;
}

/// Every MD function's state keywords (equilibration None: default_equilibration(steps)).
py::dict md_state_defaults(const ktc::MdState& s) {
  return py::dict("N"_a = s.particles, "steps"_a = s.steps, "dt"_a = s.dt, "seed"_a = s.seed, "m"_a = s.mass,
                  "k_B"_a = s.boltzmann, "skin"_a = s.skin);
}

/// A registry method's keywords: the state's, the elongation, the method's options, the target's.
template <class O, class R>
py::dict state_point_defaults(const ktc::StatePointMethod<O, R>& m) {
  const O o;
  const ktc::MdState& s = o.*m.state;
  py::dict d = md_state_defaults(s);
  d["elongation"] = s.elongation;
  ktcpy::add_method_defaults(m.description, d);
  if (m.target) d["target_error"] = (o.*m.target).error, d["max_steps"] = (o.*m.target).max_steps;
  return d;
}

/// A registry method as data (ktcpy::method_description) with what its entry says beyond it.
template <class O, class R>
py::dict state_point_description(const ktc::StatePointMethod<O, R>& m) {
  py::dict d = ktcpy::method_description(m.description);
  d["state_point"] = true, d["target"] = m.target != nullptr, d["target_what"] = m.target_what;
  d["lammps"] = m.lammps != nullptr, d["threads"] = m.threads != nullptr, d["subcommand"] = ktc::subcommand_name(m);
  return d;
}

/// Adds the MD entries to `d`.
void add_md_defaults(py::dict& d) {
  const ktc::EosOptions eos;
  py::dict e = md_state_defaults(eos.state);
  ktcpy::add_method_defaults(ktc::eos_method(), e);
  d["md_eos"] = e;
  ktc::for_each_state_point_method([&d](const auto& m) { d[m.description.name.c_str()] = state_point_defaults(m); });
  py::dict g = state_point_defaults(ktc::green_kubo_method());
  d["green_kubo_binary"] = g;  // the same options (green_kubo_binary takes GreenKuboOptions)
  const ktc::SllodOptions sl;
  py::dict s = md_state_defaults(sl.state);
  ktcpy::add_method_defaults(ktc::sllod_method(), s);
  s["target_error"] = sl.target.error, s["max_steps"] = sl.target.max_steps;
  d["sllod_shear"] = s;
}

/// d[m.name]: the defaults of the described method m's options.
template <class O, class R>
void add_described_defaults(py::dict& d, const ktc::Method<O, R>& m) {
  py::dict e;
  ktcpy::add_method_defaults(m, e);
  d[m.name.c_str()] = e;
}

/// Adds the dilute-gas entries to `d`.
void add_dilute_defaults(py::dict& d) {
  add_described_defaults(d, ktc::sph_dilute_method());
  add_described_defaults(d, ktc::deflection_method());
  add_described_defaults(d, ktc::cross_section_method());
  add_described_defaults(d, ktc::omega_method());
  const ktc::SonineOrderOptions order;
  py::dict transport("order"_a = order.order);  // not a plain number (1 … 11, or converged): not described
  ktcpy::add_method_defaults(ktc::transport_method(), transport);
  d["transport"] = transport;
  d["mixture_transport"] = mixture_defaults();
  d["mixture"] = py::dict("dim"_a = ktc::default_mixture_dim);
  py::dict enskog_mixture;  // Enskog's hard-body mixture: its description's (order a count there)
  ktcpy::add_method_defaults(ktc::enskog_mixture_method(), enskog_mixture);
  d["enskog_mixture_transport"] = enskog_mixture;
  add_described_defaults(d, ktc::virial_method());
  add_described_defaults(d, ktc::bird_equilibrium_method());  // rtol: the χ table's tolerance
  add_described_defaults(d, ktc::bird_shear_method());
  py::dict exp;  // the description's (k_B: units="si" or "reduced" decides it), and the order written by hand
  ktcpy::add_method_defaults(ktc::export_method(), exp);
  exp["order"] = ktc::ExportMethodOptions{}.sonine.order;
  d["export"] = exp;
}

}  // namespace

void bind_defaults(py::module_& m) {
  m.def("defaults", [] {
    py::dict d;
    add_dilute_defaults(d);
    add_md_defaults(d);
    return d;
  }, "The library's defaults by Python function and keyword (ktc_defaults.cpp).");
  m.def("methods", [] {
    py::dict d;
    ktc::for_each_state_point_method([&d](const auto& m) { d[m.description.name.c_str()] = state_point_description(m); });
    ktc::for_each_described_method([&d](const auto& m) {
      py::dict e = ktcpy::method_description(m);
      e["state_point"] = false;
      d[m.name.c_str()] = e;
    });
    return d;
  }, "The methods described once in the library (ktc/core/method.hpp): options (key, kind, default, help) and columns.");
}
