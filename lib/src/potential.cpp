#include "ktc/potential.hpp"

#include "golden.hpp"

#include <algorithm>

namespace ktc {

OrbitMaxima scan_orbit_maxima(const std::function<double(double)>& F, double lo, double hi, int n) {
  OrbitMaxima m;
  const double q = std::pow(hi / lo, 1.0 / n);
  auto minus_F = [&F](double r) { return -F(r); };
  double r_prev = lo, f_prev = F(lo), r_cur = lo * q, f_cur = F(r_cur);
  for (int i = 2; i <= n; ++i) {
    const double r_next = lo * std::pow(q, i), f_next = F(r_next);
    const bool is_max = f_cur >= f_prev && f_cur > f_next, is_min = f_cur <= f_prev && f_cur < f_next;
    OrbitMaxima::Branch* last = m.size > 0 ? &m.branch[static_cast<std::size_t>(m.size - 1)] : nullptr;
    if (std::isfinite(f_cur) && is_max && m.size < static_cast<int>(m.branch.size())) {
      const detail::Maximum mx = detail::golden_maximum(F, r_prev, r_next);
      m.branch[static_cast<std::size_t>(m.size++)] = {mx.x, mx.f, infinity, F(hi)};
    } else if (std::isfinite(f_cur) && is_min && last != nullptr && std::isinf(last->r_end)) {
      const detail::Maximum mn = detail::golden_maximum(minus_F, r_prev, r_next);
      last->r_end = mn.x;
      last->F_end = -mn.f;
    }
    r_prev = r_cur, f_prev = f_cur, r_cur = r_next, f_cur = f_next;
  }
  return m;
}

template <class Shape>
std::vector<Parameter> Kernel<Shape>::parameters() const {
  std::vector<Parameter> p{{"dim", dim_}, {"h", h_}};
  if constexpr (std::is_same_v<Shape, shapes::TruncatedGaussian>) p.emplace_back("qc", shape_.qc);
  if constexpr (std::is_same_v<Shape, shapes::HooverPosch>) p.emplace_back("eps", a_);
  return p;
}

template class Kernel<shapes::Lucy>;
template class Kernel<shapes::HooverPosch>;
template class Kernel<shapes::CubicSpline>;
template class Kernel<shapes::QuinticSpline>;
template class Kernel<shapes::WendlandC2>;
template class Kernel<shapes::WendlandC4>;
template class Kernel<shapes::WendlandC6>;
template class Kernel<shapes::TruncatedGaussian>;

HardSphere::HardSphere(int dim, double sigma) : dim_(dim), sigma_(sigma) {
  require_dimension("HardSphere", dim);
  require_positive("HardSphere", "sigma", sigma);
}
std::vector<Parameter> HardSphere::parameters() const { return {{"dim", dim_}, {"sigma", sigma_}}; }

InversePower::InversePower(int dim, double n, double eps, double sigma) : dim_(dim), n_(n), eps_(eps), sigma_(sigma) {
  require_dimension("InversePower", dim);
  require_positive("InversePower", "n", n);
  require_positive("InversePower", "eps", eps);
  require_positive("InversePower", "sigma", sigma);
}
std::vector<Parameter> InversePower::parameters() const {
  return {{"dim", dim_}, {"n", n_}, {"eps", eps_}, {"sigma", sigma_}};
}

LennardJones::LennardJones(int dim, double eps, double sigma) : dim_(dim), eps_(eps), sigma_(sigma) {
  require_dimension("LennardJones", dim);
  require_positive("LennardJones", "eps", eps);
  require_positive("LennardJones", "sigma", sigma);
}
std::vector<Parameter> LennardJones::parameters() const { return {{"dim", dim_}, {"eps", eps_}, {"sigma", sigma_}}; }

UserPotential::UserPotential(UserPotentialSpec spec) : spec_(std::move(spec)) {
  if (!spec_.phi) throw InvalidArgument("UserPotential", "phi", "empty", "a callable is required");
  if (!spec_.dphi) throw InvalidArgument("UserPotential", "dphi", "empty", "a callable is required");
  require_dimension("UserPotential", spec_.dim);
  if (!(spec_.range > 0))
    throw InvalidArgument("UserPotential", "range", format_value(spec_.range), "must be > 0 (or infinity)");
  range_ = spec_.range;
  if (spec_.knots.size() > knots_.r.size())
    throw InvalidArgument("UserPotential", "knots", std::to_string(spec_.knots.size()), "at most 4 break points");
  std::vector<double> k = spec_.knots;
  std::sort(k.begin(), k.end());
  for (double r : k) {
    if (!(r > 0 && r < range_))
      throw InvalidArgument("UserPotential", "knots", format_value(r), "break points must lie in (0, range)");
    knots_.r[knots_.size++] = r;
  }
  const double v0 = spec_.phi(0.0);
  phi0_ = std::isfinite(v0) ? v0 : infinity;
  if (!spec_.monotone) {
    const double L = std::isfinite(range_) ? range_ : 1.0;
    orbit_maxima_ = scan_orbit_maxima([this](double r) { return phi(r) + 0.5 * r * dphi(r); }, 1e-2 * L,
                                      std::isfinite(range_) ? range_ : 1e3);
  }
}
std::vector<Parameter> UserPotential::parameters() const {
  if (!spec_.parameters.empty()) return spec_.parameters;
  return {{"dim", spec_.dim}, {"range", range_}};
}

ChebyshevPotential::ChebyshevPotential(ChebyshevSeries phi, int dim, bool monotone, std::vector<Parameter> parameters,
                                       std::string spec)
    : range_(phi.length()), dim_(dim), monotone_(monotone) {
  require_dimension("ChebyshevPotential", dim);
  require_positive("ChebyshevPotential", "range", range_);
  auto s = std::make_shared<Shared>();
  s->phi = std::move(phi);
  s->parameters = std::move(parameters);
  s->spec = std::move(spec);
  s_ = s;
  if (!monotone)
    s->orbit_maxima = scan_orbit_maxima([this](double r) { return this->phi(r) + 0.5 * r * dphi(r); }, 1e-2 * range_, range_);
}

std::string Potential::spec() const {
  if (const auto* u = std::get_if<UserPotential>(&v_); u && !u->spec_text().empty()) return u->spec_text();
  if (const auto* c = std::get_if<ChebyshevPotential>(&v_); c && !c->spec_text().empty()) return c->spec_text();
  std::string s = name();
  const auto ps = parameters();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    s += (i == 0 ? ':' : ',');
    s += ps[i].first + "=" + format_value(ps[i].second);
  }
  return s;
}

}  // namespace ktc
