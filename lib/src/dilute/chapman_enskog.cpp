#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/core/constants.hpp>

#include <cmath>

namespace ktc {

double first_order_eucken_ratio(int dim) {
  require_dimension("first_order_eucken_ratio", dim);
  return dim * (dim + 2) / (2.0 * (dim - 1));
}

double bgk_eucken_ratio(int dim) {
  first_order_eucken_ratio(dim);  // validates dim
  return 0.5 * (dim + 2);
}

double fokker_planck_eucken_ratio(int dim) {
  first_order_eucken_ratio(dim);
  return (dim + 2) / 3.0;
}

TransportResult first_order_transport(const CollisionIntegralResult& om, const CollisionOptions& opt) {
  if (om.lmax < 2 || om.smax < 2)
    throw InvalidArgument("first_order_transport", "omega", "lmax = " + std::to_string(om.lmax) + ", smax = " + std::to_string(om.smax),
                          "needs Ω^(1,1) and Ω^(2,2)");
  TransportResult t;
  t.T = om.T;
  const double kT = opt.boltzmann * om.T, m = opt.mass;
  const double o11 = om.omega(1, 1), o22 = om.omega(2, 2);
  const double e11 = om.omega_error(1, 1) / o11, e22 = om.omega_error(2, 2) / o22;
  if (om.dim == 3) {
    t.eta = 5 * kT / (8 * o22);
    t.nD = 3 * kT / (8 * m * o11);
  } else {
    t.eta = kT / (2 * root_pi * o22);
    t.nD = kT / (2 * root_pi * m * o11);
  }
  t.kappa = first_order_eucken_ratio(om.dim) * (opt.boltzmann / m) * t.eta;
  t.eta_error = t.eta * e22;
  t.kappa_error = t.kappa * e22;
  t.nD_error = t.nD * e11;
  t.cross_sections = om.cross_sections;
  t.chi_evaluations = om.chi_evaluations;
  t.evaluations = om.evaluations;
  t.status = om.status;
  // Over- or underflow (T far outside the range where the cross sections are representable) is
  // reported, never returned as a plain number.
  for (double v : {t.eta, t.eta_error, t.kappa, t.nD, t.nD_error})
    if (!std::isfinite(v)) t.status = worst(t.status, Status::degenerate);
  if (!(o22 > 0) || !(o11 > 0)) t.status = worst(t.status, Status::degenerate);
  return t;
}

TransportResult first_order_transport(const Potential& p, double T, const CollisionOptions& opt) {
  return first_order_transport(collision_integrals(p, T, 2, 2, opt, {{2, 2}}), opt);
}

std::vector<TransportResult> first_order_transport(const Potential& p, const std::vector<double>& T,
                                                   const CollisionOptions& opt) {
  const std::vector<CollisionIntegralResult> om = collision_integrals(p, T, 2, 2, opt, {{2, 2}});
  std::vector<TransportResult> out;
  out.reserve(om.size());
  for (const CollisionIntegralResult& o : om) out.push_back(first_order_transport(o, opt));
  return out;
}

}  // namespace ktc
