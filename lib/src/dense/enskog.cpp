// Enskog theory and the equivalent hard body: see ktc/dense/enskog.hpp.
#include <ktc/dense/enskog.hpp>

#include <cmath>

namespace ktc {

namespace {
constexpr double pi = 3.14159265358979323846;

void require_packing(const char* fn, double phi) {
  if (!(phi >= 0 && phi < 1)) throw InvalidArgument(fn, "packing", format_value(phi), "must be in [0, 1)");
}
}  // namespace

double henderson_contact_value(double phi) {
  require_packing("henderson_contact_value", phi);
  return (1 - 7 * phi / 16) / ((1 - phi) * (1 - phi));
}

double carnahan_starling_contact_value(double phi) {
  require_packing("carnahan_starling_contact_value", phi);
  return (1 - phi / 2) / std::pow(1 - phi, 3);
}

double contact_value(int dim, double phi) {
  require_dimension("contact_value", dim);
  return dim == 2 ? henderson_contact_value(phi) : carnahan_starling_contact_value(phi);
}

EnskogResult enskog_ratios(int dim, double y, double chi) {
  require_dimension("enskog_ratios", dim);
  require_nonnegative("enskog_ratios", "b_rho", y);
  require_positive("enskog_ratios", "chi", chi);
  EnskogResult r;
  if (dim == 2) {
    r.eta = 1 / chi + y + 0.8729 * y * y * chi;
    r.kappa = 1 / chi + 1.5 * y + 0.8718 * y * y * chi;
  } else {
    r.eta = 1 / chi + 0.8 * y + 0.7614 * y * y * chi;
    r.kappa = 1 / chi + 1.2 * y + 0.7574 * y * y * chi;
  }
  r.D = 1 / chi;
  return r;
}

EquivalentHardBodyResult equivalent_hard_body(int dim, double density, double ratio) {
  const char* fn = "equivalent_hard_body";
  require_dimension(fn, dim);
  require_positive(fn, "density", density);
  require_finite(fn, "thermal_pressure_ratio", ratio);
  EquivalentHardBodyResult h;
  const double target = ratio - 1, per_phi = dim == 2 ? 2.0 : 4.0;  // bρ = per_phi · φ
  if (!(target > 0)) {
    h.status = Status::degenerate;
    return h;
  }
  auto excess = [&](double phi) { return per_phi * phi * contact_value(dim, phi); };
  double lo = 0, hi = 1;  // excess → ∞ as φ → 1
  for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < target ? lo : hi) = mid;
  }
  h.packing = 0.5 * (lo + hi);
  h.chi = contact_value(dim, h.packing);
  h.b_rho = per_phi * h.packing;
  h.sigma = dim == 2 ? std::sqrt(4 * h.packing / (pi * density)) : std::cbrt(6 * h.packing / (pi * density));
  h.ratios = enskog_ratios(dim, h.b_rho, h.chi);
  return h;
}

}  // namespace ktc
