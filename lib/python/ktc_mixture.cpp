// ktc._ktc.mixture() and mixture_transport(): the library's mixture (ktc/mixture/mixture_spec.hpp) and its
// Chapman–Enskog transport (ktc/mixture/mixture_transport.hpp) over temperatures × compositions, as flat
// columns named by ktc::mixture_columns (ktc-mixture's names); shapes are the Python layer's.
#include "interruptible.hpp"
#include "method_binding.hpp"

#include <ktc/mixture/mixture_method.hpp>
#include <ktc/mixture/mixture_spec.hpp>
#include <ktc/mixture/mixture_transport.hpp>
#include <ktc/core/parallel.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;

namespace {

/// Rows T-major: row t·C + c for temperature t and composition c. The options (max_order, tol, rtol,
/// k_B, max_evaluations) are ktc::mixture_transport_method()'s, read from `options`; `order` is
/// written by hand (0: converged; the description's file comment says why).
py::dict mixture_transport(const ktc::Mixture& mix, const std::vector<double>& T, const std::vector<std::vector<double>>& x,
                           int order, const py::dict& options, int threads, std::optional<double> p) {
  ktc::MixtureTransportOptions m;
  ktcpy::apply_method_options(ktc::mixture_transport_method(), options, m);
  m.sonine.order = order, m.collision.threads = threads;
  const ktc::SonineOrderOptions& so = m.sonine;
  const ktc::CollisionOptions& o = m.collision;
  ktc::validate_threads("mixture_transport", threads);
  ktc::MixtureColumnOptions columns;
  columns.boltzmann = o.boltzmann;
  if (p) ktc::validate_pressure("ktc.mixture_transport", *p), columns.pressure = *p;
  const std::vector<ktc::MixtureCoefficientsResult> r =
      ktcpy::interruptible([&] { return ktc::mixture_transport(mix, T, x, so, o); });
  std::map<std::string, std::vector<double>> c;
  std::vector<std::string> names;
  for (const ktc::MixtureCoefficientsResult& v : r) {
    for (const ktc::NamedValue& n : ktc::mixture_columns(mix, v, columns)) {
      if (!c.count(n.name)) names.push_back(n.name);
      c[n.name].push_back(n.value);
    }
    c["T"].push_back(v.T);
    c["status"].push_back(static_cast<double>(static_cast<int>(v.status)));
  }
  py::dict d;  // T first, the library's order, the status last
  names.insert(names.begin(), "T");
  names.emplace_back("status");
  for (const std::string& k : names) d[k.c_str()] = py::array_t<double>(static_cast<py::ssize_t>(c[k].size()), c[k].data());
  return d;
}

/// A Python list literal of texts: ['a', 'b'] (the texts hold no quote or backslash: the spec grammar's).
std::string list_literal(const std::vector<std::string>& texts) {
  std::string out = "[";
  for (std::size_t i = 0; i < texts.size(); ++i) out += (i ? ", '" : "'") + texts[i] + "'";
  return out + "]";
}

/// The call that makes the same mixture, from the library's text form (ktc::mixture_text): species
/// with their masses, the pairs given, the rule.
std::string mixture_repr(const ktc::Mixture& mix) {
  const ktc::MixtureText t = ktc::mixture_text(mix);
  return "ktc.mixture(" + list_literal(t.species) + (t.pairs.empty() ? "" : ", pairs=" + list_literal(t.pairs)) +
         (t.rule == "none" ? "" : ", rule='" + t.rule + "'") + ")";
}

}  // namespace

void bind_mixture(py::module_& m) {
  py::class_<ktc::Mixture>(m, "Mixture", "A ktc gas mixture (see ktc.mixture).")
      .def("__repr__", &mixture_repr)
      .def_property_readonly("size", &ktc::Mixture::size)
      .def_property_readonly("dim", &ktc::Mixture::dim)
      .def_property_readonly("rule", [](const ktc::Mixture& x) { return ktc::to_string(x.rule()); })
      .def_property_readonly("names", [](const ktc::Mixture& x) {
        std::vector<std::string> n;
        for (int i = 0; i < x.size(); ++i) n.push_back(x.species(i).name);
        return n;
      })
      .def_property_readonly("masses", [](const ktc::Mixture& x) {
        std::vector<double> n;
        for (int i = 0; i < x.size(); ++i) n.push_back(x.mass(i));
        return n;
      })
      .def("pair", &ktc::Mixture::pair, py::arg("i"), py::arg("j"), "the pair potential of species i and j")
      .def("by_rule", &ktc::Mixture::by_rule, py::arg("i"), py::arg("j"));
  m.def("parse_mixture", &ktc::parse_mixture, py::arg("species"), py::arg("pairs"), py::arg("rule"), py::arg("default_dim"));
  m.def("parse_species", [](const std::string& text, int dim) {
    const ktc::MixtureSpecies s = ktc::parse_species(text, dim);
    return py::make_tuple(s.name, s.potential, s.mass);
  }, py::arg("text"), py::arg("default_dim"));
  m.def("parse_pair", [](const std::string& text, int dim) {
    ktc::PairSpec p = ktc::parse_pair(text, dim);
    return py::make_tuple(p.first, p.second, p.potential);
  }, py::arg("text"), py::arg("default_dim"));
  m.def("make_mixture",
        [](const std::vector<std::string>& names, const std::vector<double>& masses, const std::vector<ktc::Potential>& pots,
           const std::map<std::pair<int, int>, ktc::Potential>& unlike, const std::string& rule) {
          std::vector<ktc::MixtureSpecies> s;
          for (std::size_t i = 0; i < names.size() && i < masses.size() && i < pots.size(); ++i) s.push_back({names[i], masses[i], pots[i]});
          return ktc::Mixture(std::move(s), ktc::mixing_rule_from_string(rule), unlike);
        },
        py::arg("names"), py::arg("masses"), py::arg("potentials"), py::arg("unlike"), py::arg("rule"));
  m.def("mixing_rules", &ktc::mixing_rule_names);
  m.def("mixture_transport", &mixture_transport, py::arg("mixture"), py::arg("T"), py::arg("x"), py::arg("order"),
        py::arg("options"), py::arg("threads"), py::arg("p"));
  m.attr("thermal_diffusion_convention") = ktc::thermal_diffusion_convention;
}
