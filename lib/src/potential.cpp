#include "ktc/potential.hpp"

#include <algorithm>

namespace ktc {
namespace {

void require_dim(const char* function, int dim) {
  if (dim != 2 && dim != 3) throw InvalidArgument(function, "dim", std::to_string(dim), "must be 2 or 3");
}

}  // namespace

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
  require_dim("HardSphere", dim);
  require_positive("HardSphere", "sigma", sigma);
}
std::vector<Parameter> HardSphere::parameters() const { return {{"dim", dim_}, {"sigma", sigma_}}; }

InversePower::InversePower(int dim, double n, double eps, double sigma) : dim_(dim), n_(n), eps_(eps), sigma_(sigma) {
  require_dim("InversePower", dim);
  require_positive("InversePower", "n", n);
  require_positive("InversePower", "eps", eps);
  require_positive("InversePower", "sigma", sigma);
}
std::vector<Parameter> InversePower::parameters() const {
  return {{"dim", dim_}, {"n", n_}, {"eps", eps_}, {"sigma", sigma_}};
}

LennardJones::LennardJones(int dim, double eps, double sigma) : dim_(dim), eps_(eps), sigma_(sigma) {
  require_dim("LennardJones", dim);
  require_positive("LennardJones", "eps", eps);
  require_positive("LennardJones", "sigma", sigma);
}
std::vector<Parameter> LennardJones::parameters() const { return {{"dim", dim_}, {"eps", eps_}, {"sigma", sigma_}}; }

UserPotential::UserPotential(UserPotentialSpec spec) : spec_(std::move(spec)) {
  if (!spec_.phi) throw InvalidArgument("UserPotential", "phi", "empty", "a callable is required");
  if (!spec_.dphi) throw InvalidArgument("UserPotential", "dphi", "empty", "a callable is required");
  require_dim("UserPotential", spec_.dim);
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
}
std::vector<Parameter> UserPotential::parameters() const {
  return {{"dim", spec_.dim}, {"range", range_}};
}

std::string Potential::spec() const {
  std::string s = name();
  const auto ps = parameters();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    s += (i == 0 ? ':' : ',');
    s += ps[i].first + "=" + format_value(ps[i].second);
  }
  return s;
}

}  // namespace ktc
