// The dense fluid in the compiled Python layer: the MD functions (the registry's state-point
// methods generated from their descriptions, the EOS, the binary mixture, SLLOD) and Enskog's
// theory.
#include "binding_support.hpp"
#include "md_settings.hpp"
#include "method_binding.hpp"

#include <ktc/dense/enskog.hpp>
#include <ktc/dense/enskog_mixture.hpp>
#include <ktc/md/eos.hpp>
#include <ktc/md/eos_method.hpp>
#include <ktc/md/green_kubo_binary.hpp>
#include <ktc/md/green_kubo_method.hpp>
#include <ktc/methods.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/md/sllod_method.hpp>
#include <ktc/mixture/mixture_spec.hpp>

#include <pybind11/stl.h>

namespace py = pybind11;
using namespace ktcpy;

namespace {

/// The EOS at each (ρ, T): the columns of ktc::eos_method(), its options from the keywords.
py::dict md_eos(const ktc::Potential& p, const Array& rho, const Array& T, const py::dict& opt, int threads) {
  const std::vector<double> d = to_vector(rho), t = to_vector(T);
  const MdSettings o(opt);
  const auto& method = ktc::eos_method();
  ktc::EosOptions base;
  ktcpy::apply_method_options(method, opt, base);
  base.integrator = o.integrator;
  return to_dict(for_each_element(d.size(), threads, method.column_names(), [&](std::size_t i, Columns& c) {
    ktc::EosOptions m = base;
    m.state = o.at(d[i], t[i], i);
    const ktc::EosResult r = ktc::md_eos(p, m);
    for (const auto& col : method.columns) c.at(col.name)[i] = ktcpy::column_code(col, r);
  }));
}


/// A state-point method of the registry (ktc/methods.hpp) at each (ρ, T): its options from
/// the keywords (ktcpy::apply_method_options), the state, target and engine from MdSettings, its
/// columns as arrays. State points run in parallel on `threads` unless the method takes the threads
/// itself (Green–Kubo's runs); element i's seeds are ktc::state_point_seed(seed, i, streams).
template <class O, class R>
py::dict state_point_method(const ktc::StatePointMethod<O, R>& m, const ktc::Potential& p, const Array& rho, const Array& T,
                            const py::dict& opt, int threads) {
  const std::vector<double> d = to_vector(rho), t = to_vector(T);
  const MdSettings o(opt);
  if (o.use_lammps() && !m.lammps)
    throw ktc::InvalidArgument("ktc." + m.description.name, "engine", "lammps", "is not available for this method (native only)");
  O base;
  ktcpy::apply_method_options(m.description, opt, base);
  if (m.target) base.*m.target = o.target;
  const std::uint64_t streams = m.streams ? m.streams(base) : 1;
  auto at = [&](std::size_t i) {
    O x = base;
    x.*m.state = o.at(d[i], t[i], i, streams);
    if (m.threads) x.*m.threads = threads;
    return x;
  };
  std::vector<std::function<void()>> checks;  // every element's refusals before the first run, in one message
  for (std::size_t i = 0; i < d.size(); ++i) checks.emplace_back([&, i] { ktc::validate_state_point(m, at(i), p, o.use_lammps()); });
  ktc::check_all(checks);
  return to_dict(for_each_run(d.size(), m.threads ? 1 : threads, m.description.column_names(),
                              [&](std::size_t i, Columns& c, const std::atomic<bool>& stop) {
    const O x = at(i);
    ktc::LammpsOptions lo = o.lammps;
    lo.cancel = &stop;
    const R r = o.use_lammps() ? m.lammps(p, x, lo) : m.run(p, x);
    for (const auto& col : m.description.columns) c.at(col.name)[i] = ktcpy::column_code(col, r);
  }));
}


/// A binary mixture by Green–Kubo at each (ρ, T), one after the other (the runs of each on
/// `threads`): the columns of ktc::binary_columns and the status.
py::dict green_kubo_binary(const ktc::Mixture& mix, const Array& rho, const Array& T, const std::vector<double>& x,
                           const py::dict& opt, int threads) {
  const std::vector<double> d = to_vector(rho), t = to_vector(T);
  const MdSettings o(opt);
  if (mix.size() != 2)
    throw ktc::InvalidArgument("ktc.green_kubo_binary", "mix", std::to_string(mix.size()) + " species", "a binary mixture has 2");
  ktc::GreenKuboOptions base;  // green_kubo_binary takes Green-Kubo's options
  ktcpy::apply_method_options(ktc::green_kubo_method().description, opt, base);
  const ktc::PairTable table = ktc::pair_table(mix);
  const ktc::MdMixture counts = ktc::md_mixture(mix, x, o.base.particles);
  const std::string A = mix.species(0).name, B = mix.species(1).name;
  std::vector<std::string> names{"status"};
  for (const ktc::NamedValue& n : ktc::binary_columns(ktc::BinaryGreenKuboResult{}, A, B)) names.push_back(n.name);
  return to_dict(for_each_element(d.size(), 1, names, [&](std::size_t i, Columns& c) {
    ktc::GreenKuboOptions g = base;
    g.state = o.at(d[i], t[i], i, static_cast<std::uint64_t>(base.runs));
    g.threads = threads;
    const ktc::BinaryGreenKuboResult r = ktc::green_kubo_binary(table, counts, g);
    for (const ktc::NamedValue& n : ktc::binary_columns(r, A, B)) c.at(n.name)[i] = n.value;
    c.at("status")[i] = status_code(r.run.status);
  }));
}

py::dict sllod_shear(const ktc::Potential& p, const Array& rho, const Array& T, const Array& rate, const py::dict& opt, int threads) {
  const std::vector<double> d = to_vector(rho), t = to_vector(T), g = to_vector(rate);
  const MdSettings o(opt);
  if (o.use_lammps() && o.thermostat != ktc::Thermostat::gaussian)
    throw ktc::InvalidArgument("ktc", "thermostat", ktc::to_string(o.thermostat),
                               "applies to the native engine (LAMMPS thermostats by Nose-Hoover)");
  const auto& method = ktc::sllod_method();
  ktc::SllodOptions base;
  ktcpy::apply_method_options(method, opt, base);
  return to_dict(for_each_run(d.size(), threads, method.column_names(), [&](std::size_t i, Columns& c, const std::atomic<bool>& stop) {
    ktc::SllodOptions so = base;
    so.state = o.at(d[i], t[i], i);
    so.rate = g[i];
    so.thermostat = o.thermostat, so.target = o.target;
    ktc::LammpsOptions lo = o.lammps;
    lo.cancel = &stop;
    const ktc::SllodResult r = o.use_lammps() ? ktc::lammps_shear(p, so, lo) : ktc::sllod_shear(p, so);
    for (const auto& col : method.columns) c.at(col.name)[i] = ktcpy::column_code(col, r);
  }));
}


/// One coefficient's Sonine sequence as `name`, `name_error`, `name_condition` (arrays over the
/// orders 1 … N), `name_converged_order` and `name_status` (its own).
void put_sequence(py::dict& d, const std::string& name, const ktc::SonineSequenceResult& s) {
  d[py::str(name)] = py::array_t<double>(static_cast<py::ssize_t>(s.value.size()), s.value.data());
  d[py::str(name + "_error")] = py::array_t<double>(static_cast<py::ssize_t>(s.error.size()), s.error.data());
  d[py::str(name + "_condition")] = py::array_t<double>(static_cast<py::ssize_t>(s.condition.size()), s.condition.data());
  d[py::str(name + "_converged_order")] = s.converged_order;
  d[py::str(name + "_status")] = std::string(ktc::to_string(s.status));
}

/// Enskog's hard-body mixture (ktc/dense/enskog_mixture.hpp): the sequences of η and κ, the
/// Maxwellian parts, K per species, χ and the diffusion ratios S × S, the status.
py::dict enskog_mixture_transport(int dim, const std::vector<double>& sigma, const std::vector<double>& mass,
                                  const std::vector<double>& n, double T, int order, const std::vector<double>& chi,
                                  double boltzmann, double tol) {
  const ktc::HardMixtureTransportResult r =
      ktc::enskog_mixture_transport(dim, sigma, mass, n, T, order, boltzmann, chi, tol);
  const auto S = static_cast<py::ssize_t>(sigma.size());
  py::dict d;
  put_sequence(d, "eta", r.eta);
  put_sequence(d, "kappa", r.kappa);
  d["eta_maxwellian"] = r.eta_maxwellian, d["kappa_maxwellian"] = r.kappa_maxwellian;
  d["K_eta"] = py::array_t<double>(S, r.K_eta.data()), d["K_kappa"] = py::array_t<double>(S, r.K_kappa.data());
  d["chi"] = py::array_t<double>({S, S}, r.chi.data());
  d["diffusion_ratio"] = py::array_t<double>({S, S}, r.diffusion_ratio.data());
  d["status"] = std::string(ktc::to_string(r.status));
  return d;
}

}  // namespace

/// The dense fluid: the MD methods and Enskog's theory.
void bind_dense(py::module_& m) {
  m.def("md_eos", &md_eos, py::arg("pot"), py::arg("rho"), py::arg("T"), py::arg("options"), py::arg("threads"));
  m.def("green_kubo_binary", &green_kubo_binary, py::arg("mix"), py::arg("rho"), py::arg("T"), py::arg("x"), py::arg("options"),
        py::arg("threads"));
  m.def("sllod_shear", &sllod_shear, py::arg("pot"), py::arg("rho"), py::arg("T"), py::arg("rate"), py::arg("options"),
        py::arg("threads"));
  ktc::for_each_state_point_method([&m](const auto& method) {
    m.def(method.description.name.c_str(), [&method](const ktc::Potential& p, const Array& rho, const Array& T, const py::dict& opt, int threads) {
      return state_point_method(method, p, rho, T, opt, threads);
    }, py::arg("pot"), py::arg("rho"), py::arg("T"), py::arg("options"), py::arg("threads"));
  });
  m.def("enskog_ratios", [](int dim, double b_rho, double chi) {
    const ktc::EnskogResult r = ktc::enskog_ratios(dim, b_rho, chi);
    py::dict d;
    d["eta"] = r.eta, d["kappa"] = r.kappa, d["D"] = r.D;
    return d;
  }, py::arg("dim"), py::arg("b_rho"), py::arg("chi"));
  m.def("enskog_mixture_transport", &enskog_mixture_transport, py::arg("dim"), py::arg("sigma"), py::arg("mass"), py::arg("n"),
        py::arg("T"), py::arg("order"), py::arg("chi"), py::arg("boltzmann"), py::arg("tol"));
  m.def(
      "equivalent_hard_body",
      [](int dim, double rho, double ratio) {
        const ktc::EquivalentHardBodyResult h = ktc::equivalent_hard_body(dim, rho, ratio);
        py::dict d;
        d["sigma"] = h.sigma, d["packing"] = h.packing, d["chi"] = h.chi, d["b_rho"] = h.b_rho,
        d["eta_ratio"] = h.ratios.eta;
        d["kappa_ratio"] = h.ratios.kappa, d["D_ratio"] = h.ratios.D,
        d["status"] = std::string(ktc::to_string(h.status));
        return d;
      },
      py::arg("dim"), py::arg("rho"), py::arg("thermal_pressure_ratio"));
}
