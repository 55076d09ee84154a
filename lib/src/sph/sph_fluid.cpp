// An SPH fluid in its user's terms, and ktc's mapping of it (ktc/sph/sph_fluid.hpp).
#include <ktc/sph/sph_fluid.hpp>

#include <ktc/core/error.hpp>
#include <ktc/potential/kernels.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/sph/binary_encounter.hpp>

#include "core/enum_names.hpp"

#include <cmath>
#include <type_traits>

namespace ktc {

const char* to_string(SmoothingConvention c) noexcept {
  switch (c) {
    case SmoothingConvention::pysph: return "pysph";
    case SmoothingConvention::support: return "support";
  }
  return "?";
}

SmoothingConvention smoothing_convention_from_string(const std::string& name) {
  return detail::enum_from_string("smoothing_convention_from_string", name,
                                  {SmoothingConvention::pysph, SmoothingConvention::support}, "convention");
}

namespace {

template <class T>
struct KernelShape : std::false_type {};
template <class S>
struct KernelShape<Kernel<S>> : std::true_type {
  static constexpr double pysph_support = S::pysph_support;
};

/// The kernel's support in PySPH's smoothing lengths (0: none), or −1 when `p` is not a kernel.
double pysph_support_of(const Potential& p) {
  return std::visit([](const auto& k) {
    using K = KernelShape<std::decay_t<decltype(k)>>;
    if constexpr (K::value) return K::pysph_support;
    else return -1.0;
  }, p.variant());
}

/// ktc's kernel `name` in dimension `dim` with support radius R (the catalogue's parser: aliases,
/// did-you-mean).
Potential kernel_potential(const std::string& name, int dim, double R) {
  return parse_potential(name + ":dim=" + std::to_string(dim) + ",h=" + format_value(R));
}

}  // namespace

double support_radius(const std::string& kernel, SmoothingConvention c, double h) {
  const char* fn = "support_radius";
  require_positive(fn, "h", h);
  const double s = pysph_support_of(parse_potential(kernel + ":dim=2"));
  if (s < 0) throw InvalidArgument(fn, "kernel", quote_input(kernel), "is not a smooth-particle kernel of ktc's catalogue");
  if (c == SmoothingConvention::support) return h;
  if (s == 0)
    throw InvalidArgument(fn, "kernel", quote_input(kernel),
                          "has no PySPH counterpart (PySPH: cubic-spline, quintic-spline, wendland-c2, -c4, -c6); "
                          "give h as the support radius (convention support)");
  return s * h;
}

SphMapping map_sph_fluid(const SphFluid& f) {
  const char* fn = "map_sph_fluid";
  require_dimension(fn, f.dim);
  require_positive(fn, "mass", f.mass);
  require_positive(fn, "number_density", f.number_density);
  require_positive(fn, "kT", f.kT);
  validate(fn, f.eos);
  const double R = support_radius(f.kernel, f.convention, f.h);
  SphMapping m{kernel_potential(f.kernel, f.dim, R), binary_encounter_potential(kernel_potential(f.kernel, f.dim, R), f.mass, f.eos)};
  m.support = R;
  m.mass_density = f.number_density * f.mass;
  m.n_star = f.number_density * std::pow(R, f.dim);
  m.T_star = f.kT / std::abs(m.pair.phi0());
  m.pressure = f.eos.pressure(m.mass_density);
  m.sound_speed = std::sqrt(f.eos.sound_speed_squared(m.mass_density));
  m.many_body = f.eos.form != EosForm::quadratic;
  return m;
}

}  // namespace ktc
