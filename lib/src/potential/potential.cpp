#include "ktc/potential/potential.hpp"

#include "ktc/potential/potential_registry.hpp"
#include "ktc/potential/potential_spec.hpp"

#include "core/enum_names.hpp"
#include "core/golden.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <limits>

namespace ktc {

void detail::require_kernel_scale(const char* name, double h, double amplitude) {
  if (h * h >= std::numeric_limits<double>::min() && std::isfinite(amplitude / h)) return;
  throw InvalidArgument(name, "h", format_value(h),
                        "out of the range of a double: h^2 must be a normal number and A/h finite (A = " + format_value(amplitude) + ")");
}
namespace {

constexpr const char* kSpecFn = "parse_potential";  // the registry's constructors report as the parser
const PotentialKey kDim{"dim", "space dimension, 2 or 3"};
const PotentialKey kSigma{"sigma", "length; default 1"};
const PotentialKey kEps{"eps", "energy; default 1"};

}  // namespace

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

/// The kernels' entries: name, alias and description from the shape; h the support radius.
template <class Shape>
std::vector<PotentialInfo> Kernel<Shape>::registry() {
  PotentialInfo e;
  e.name = Shape::name;
  if (*Shape::alias) e.aliases = {Shape::alias};
  e.description = Shape::description;
  e.soft = true;
  e.keys = {kDim, {"h", "support radius (the range); default 1"}};
  e.length_key = "h";  // the energy: the kernel's integral (PotentialInfo::energy_key)
  if constexpr (std::is_same_v<Shape, shapes::HooverPosch>) {
    e.keys = {kDim, {"h", "the range (or sigma); default 1"}, {"sigma", "the range (or h)"}, {"eps", "amplitude; default: unit integral"}};
    e.make = [](const SpecValues& v) -> Potential {
      if (v.has("h") && v.has("sigma")) throw InvalidArgument(kSpecFn, "sigma", quote_input(v.spec()), "give h or sigma, not both");
      return HooverPosch(v.dim(), v.get("sigma", v.get("h", 1)), v.get("eps", std::nan("")));
    };
  } else if constexpr (std::is_same_v<Shape, shapes::TruncatedGaussian>) {
    e.keys.push_back({"qc", "the cut in widths of the Gaussian; default 3"});
    e.make = [](const SpecValues& v) -> Potential {
      const double qc = v.get("qc", 3);
      require_positive(kSpecFn, "qc", qc);
      return TruncatedGaussian(v.dim(), v.get("h", 1), std::nan(""), shapes::TruncatedGaussian{qc});
    };
  } else {
    e.make = [](const SpecValues& v) -> Potential { return Kernel<Shape>(v.dim(), v.get("h", 1)); };
  }
  return {e};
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
std::vector<PotentialInfo> HardSphere::registry() {
  auto make = [](const SpecValues& v) -> Potential { return HardSphere(v.dim(), v.get("sigma", 1)); };
  const std::vector<PotentialKey> keys{kDim, {"sigma", "diameter; default 1"}};
  return {{"hard-disk", {}, keys, "hard disks of diameter sigma (dim=2)", 2, false, make, {}, "sigma"},
          {"hard-sphere", {}, keys, "hard spheres of diameter sigma (dim=3)", 3, false, make, {}, "sigma"}};
}

InversePower::InversePower(int dim, double n, double eps, double sigma) : dim_(dim), n_(n), eps_(eps), sigma_(sigma) {
  require_dimension("InversePower", dim);
  require_positive("InversePower", "n", n);
  require_positive("InversePower", "eps", eps);
  require_positive("InversePower", "sigma", sigma);
}
std::vector<Parameter> InversePower::parameters() const {
  return {{"dim", dim_}, {"n", n_}, {"eps", eps_}, {"sigma", sigma_}};
}
std::vector<PotentialInfo> InversePower::registry() {
  return {{"inverse-power", {"ipl"}, {kDim, {"n", "exponent; default 12"}, kEps, kSigma},
           "eps (sigma/r)^n (n=12 unless given)", 0, false,
           [](const SpecValues& v) -> Potential { return InversePower(v.dim(), v.get("n", 12), v.get("eps", 1), v.get("sigma", 1)); },
           {}, "sigma", "eps"}};
}

LennardJones::LennardJones(int dim, double eps, double sigma) : dim_(dim), eps_(eps), sigma_(sigma) {
  require_dimension("LennardJones", dim);
  require_positive("LennardJones", "eps", eps);
  require_positive("LennardJones", "sigma", sigma);
}
std::vector<Parameter> LennardJones::parameters() const { return {{"dim", dim_}, {"eps", eps_}, {"sigma", sigma_}}; }
std::vector<PotentialInfo> LennardJones::registry() {
  return {{"lennard-jones", {"lj"}, {kDim, {"eps", "well depth; default 1"}, kSigma}, "4 eps[(sigma/r)^12-(sigma/r)^6] (dim=3)", 3, false,
           [](const SpecValues& v) -> Potential { return LennardJones(v.dim(), v.get("eps", 1), v.get("sigma", 1)); },
           {0.5, 1, 2, 5, 10}, "sigma", "eps"}};
}

Mie::Mie(int dim, double n, double m, double eps, double sigma) : dim_(dim), n_(n), m_(m), eps_(eps), sigma_(sigma) {
  require_dimension("Mie", dim);
  require_positive("Mie", "m", m);
  if (!(n > m)) throw InvalidArgument("Mie", "n", format_value(n), "must be > m = " + format_value(m));
  require_positive("Mie", "eps", eps);
  require_positive("Mie", "sigma", sigma);
  c_eps_ = n / (n - m) * std::pow(n / m, m / (n - m)) * eps;
  if (!std::isfinite(c_eps_))
    throw InvalidArgument("Mie", "n", format_value(n), "the prefactor (n/(n-m))(n/m)^(m/(n-m)) overflows with m = " + format_value(m));
  if (m > 2) {  // F' = 0 where (σ/r)^{n−m} = m(m − 2)/(n(n − 2)): the barrier top
    const double r = sigma / std::pow(m * (m - 2) / (n * (n - 2)), 1 / (n - m));
    orbit_maxima_.branch[0] = {r, phi(r) + 0.5 * r * dphi(r), infinity, 0.0};
    orbit_maxima_.size = 1;
  }
}
std::vector<Parameter> Mie::parameters() const {
  return {{"dim", dim_}, {"n", n_}, {"m", m_}, {"eps", eps_}, {"sigma", sigma_}};
}
std::vector<PotentialInfo> Mie::registry() {
  return {{"mie", {}, {kDim, {"n", "repulsive exponent; default 12"}, {"m", "attractive exponent, 0 < m < n; default 6"}, {"eps", "well depth; default 1"}, kSigma},
           "C eps[(sigma/r)^n-(sigma/r)^m], C=(n/(n-m))(n/m)^(m/(n-m)) (well depth eps; 12-6 is lennard-jones; dim=3)", 3, false,
           [](const SpecValues& v) -> Potential {
             return Mie(v.dim(), v.get("n", 12), v.get("m", 6), v.get("eps", 1), v.get("sigma", 1));
           },
           {0.5, 1, 2, 5, 10}, "sigma", "eps"}};
}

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
std::vector<PotentialInfo> UserPotential::registry() { return {}; }
double UserPotential::phi_increment(double r0, double dr, long* evals) const {
  if (spec_.increment) return spec_.increment(r0, dr, evals);
  return detail::difference_increment(*this, r0, dr, evals);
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

const char* to_string(Shift s) noexcept {
  switch (s) {
    case Shift::energy: return "energy";
    case Shift::force: return "force";
    case Shift::none: return "none";
  }
  return "?";
}

const std::vector<Shift>& shifts() {
  static const std::vector<Shift> all{Shift::energy, Shift::force, Shift::none};
  return all;
}

Shift shift_from_string(const std::string& name) { return detail::enum_from_string("shift_from_string", name, shifts()); }

Shift default_shift() noexcept { return Shift::energy; }

TruncatedPotential::TruncatedPotential(const Potential& base, double rc, Shift shift)
    : base_(std::make_shared<const Potential>(base)), rc_(rc), shift_(shift), core_(base.core()),
      reference_diameter_(base.reference_diameter()), dim_(base.dim()) {
  constexpr const char* fn = "TruncatedPotential";
  require_positive(fn, "rc", rc);
  if (std::holds_alternative<TruncatedPotential>(base.variant()))
    throw InvalidArgument(fn, "potential", base.spec(), "is truncated already");
  if (!(rc > core_)) throw InvalidArgument(fn, "rc", format_value(rc), "must lie beyond the hard core " + format_value(core_));
  if (!(rc < base.range()))
    throw InvalidArgument(fn, "rc", format_value(rc), "must be below the range " + format_value(base.range()) + " of " + base.name() + " (beyond it phi = 0 already)");
  const double v = base.phi(rc), d = base.dphi(rc);
  if (!std::isfinite(v) || !std::isfinite(d))
    throw InvalidArgument(fn, "rc", format_value(rc), "phi(rc) = " + format_value(v) + ", phi'(rc) = " + format_value(d) + " are not finite");
  if (shift != Shift::none) c0_ = v;
  if (shift == Shift::force) c1_ = d;
  phi0_ = std::isfinite(base.phi0()) ? phi(0.0) : infinity;
  const Knots k = base.knots();
  for (int i = 0; i < k.size; ++i)
    if (k.r[i] < rc) knots_.r[knots_.size++] = k.r[i];
  const double d_ref = std::isfinite(reference_diameter_) ? std::min(reference_diameter_, rc) : rc;
  const double lo = std::max(core_, 1e-2 * d_ref), hi = rc * (1 - 1e-9);
  monotone_ = base.monotone();
  if (monotone_ && shift == Shift::force) {  // φ_t′ = φ′ − φ′(rc) ≤ 0 needs |φ′| ≥ |φ′(rc)| below rc
    const int n = 4000;
    for (int i = 0; i <= n && monotone_; ++i) monotone_ = !(dphi(core_ + (hi - core_) * i / n) > 0);
  }
  if (monotone_) return;
  orbit_maxima_ = scan_orbit_maxima([this](double r) { return phi(r) + 0.5 * r * dphi(r); }, lo, hi);
  // The last branch ends at rc (F_t jumps to 0 there unless the force is shifted).
  for (int i = 0; i < orbit_maxima_.size; ++i) {
    OrbitMaxima::Branch& br = orbit_maxima_.branch[static_cast<std::size_t>(i)];
    if (std::isinf(br.r_end)) br.r_end = rc, br.F_end = (v - c0_) + 0.5 * rc * (d - c1_);
  }
}

std::string TruncatedPotential::name() const { return base_->name(); }
std::vector<Parameter> TruncatedPotential::parameters() const {
  std::vector<Parameter> p = base_->parameters();
  p.emplace_back("rc", rc_);
  return p;
}
std::vector<PotentialInfo> TruncatedPotential::registry() { return {}; }

std::string Potential::spec() const {
  if (const auto* t = std::get_if<TruncatedPotential>(&v_)) {
    const std::string b = t->base().spec();
    return b + (b.find(':') == std::string::npos ? ":" : ",") + "rc=" + format_value(t->cut()) + ",shift=" + to_string(t->shift());
  }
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

std::string Potential::identity() const {
  return std::visit(
      [this](const auto& p) -> std::string {
        if constexpr (detail::has_identity<std::decay_t<decltype(p)>>::value) return p.identity();
        else return spec();
      },
      v_);
}

std::string TruncatedPotential::identity() const {
  const std::string b = base_->identity();
  return b.empty() ? b : b + "|rc=" + format_value(rc_) + ",shift=" + to_string(shift_);
}

std::string ChebyshevPotential::identity() const {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the bytes of every number that defines φ
  auto mix = [&h](double x) {
    unsigned char b[sizeof x];
    std::memcpy(b, &x, sizeof x);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ULL;
  };
  for (double c : s_->phi.coefficients()) mix(c);
  mix(range_), mix(dim_), mix(monotone_ ? 1.0 : 0.0);
  return "table#" + std::to_string(s_->phi.coefficients().size()) + "#" + std::to_string(h);
}

}  // namespace ktc
