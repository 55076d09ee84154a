#pragma once
// The MD settings of the Python layer's options dict (the state, the engine, the target), shared
// by every MD function of the compiled layer.
#include <ktc/core/error.hpp>
#include <ktc/core/seeds.hpp>
#include <ktc/core/suggest.hpp>
#include <ktc/md/lammps/lammps.hpp>
#include <ktc/md/sllod.hpp>
#include <ktc/md/state.hpp>
#include <ktc/md/target_error.hpp>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

namespace ktcpy {

namespace py = pybind11;

/// The settings of the Python layer's options dict that every MD function shares (a method's own
/// options are read from its description: ktcpy::apply_method_options), read while the GIL is held (nothing inside
/// for_each_element may touch a Python object).
struct MdSettings {
  ktc::MdState base;
  ktc::Thermostat thermostat = ktc::Thermostat::gaussian;
  ktc::Integrator integrator = ktc::Integrator::rk4;
  std::string engine = "native";
  ktc::LammpsOptions lammps;
  ktc::TargetRequest target;

  /// The keys the function has (the Python layer converted their types); equilibration None:
  /// steps/10, the apps' default.
  explicit MdSettings(const py::dict& o) {
    auto get = [&](const char* k) { return o.contains(k) ? py::object(o[k]) : py::none(); };
    base.particles = o["N"].cast<long>(), base.dt = o["dt"].cast<double>(), base.steps = o["steps"].cast<long>();
    base.equilibration = get("equilibration").is_none() ? ktc::default_equilibration(base.steps) : o["equilibration"].cast<long>();
    base.seed = o["seed"].cast<std::uint64_t>(), base.mass = o["m"].cast<double>(), base.skin = o["skin"].cast<double>();
    base.boltzmann = o["k_B"].cast<double>();
    base.elongation = o["elongation"].cast<double>();
    if (!get("thermostat").is_none())
      thermostat = ktc::thermostat_from_string(get("thermostat").cast<std::string>());
    if (!get("integrator").is_none())
      integrator = ktc::integrator_from_string(get("integrator").cast<std::string>());
    if (!get("target_error").is_none()) target.error = get("target_error").cast<double>();
    if (!get("max_steps").is_none()) target.max_steps = get("max_steps").cast<long>();
    if (!get("target_coefficients").is_none()) target.coefficients = get("target_coefficients").cast<std::vector<std::string>>();
    if (!get("engine").is_none()) engine = engine_name(get("engine").cast<std::string>());
    if (!get("lmp").is_none()) lammps.executable = get("lmp").cast<std::string>();
    if (!get("lmp_timeout").is_none()) lammps.timeout = get("lmp_timeout").cast<double>();  // judged by ktc::validate
    check_engine();
  }
  /// native or lammps, in any case (ktc::match_word); else InvalidArgument with the closest.
  static std::string engine_name(const std::string& text) {
    const std::vector<std::string> engines{"native", "lammps"};
    if (const auto i = ktc::match_word(text, engines)) return engines[*i];
    throw ktc::InvalidArgument("ktc", "engine", ktc::quote_input(text), ktc::unknown_word_reason(text, engines));
  }
  /// engine="lammps": LAMMPS' lj units (k_B = 1) and an lmp that runs, else ValueError.
  void check_engine() const {
    ktc::validate("ktc", lammps);  // with either engine: a bad lmp_timeout is never ignored
    if (!use_lammps()) return;
    if (base.boltzmann != 1)
      throw ktc::InvalidArgument("ktc", "engine", "lammps", "runs in LAMMPS' lj units: k_B must be 1");
    if (!ktc::lammps_available(lammps))
      throw ktc::InvalidArgument("ktc", "lmp", lammps.executable, "not found (apt-get install lammps)");
  }
  bool use_lammps() const { return engine == "lammps"; }
  /// The state of element i: its density and temperature, its seed ktc::state_point_seed(seed, i,
  /// streams) (ktc/core/seeds.hpp; `streams`: the method's seeds per state point), as the apps' row i.
  ktc::MdState at(double rho, double T, std::size_t i, std::uint64_t streams = 1) const {
    ktc::MdState s = base;
    s.density = rho, s.temperature = T, s.seed = ktc::state_point_seed(base.seed, i, streams);
    return s;
  }
};

}  // namespace ktcpy
