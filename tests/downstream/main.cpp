// A downstream program: the example of the README, checked. χ for hard disks must be
// π − 2 arcsin(b/σ); η for hard disks (1/2σ)(mkT/π)^{1/2}; B3/B2² for hard disks 4/3 − √3/π.
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/dilute/scattering.hpp>
#include <ktc/dilute/virial.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const ktc::Potential disks = ktc::HardSphere(2, 1.0);
  const ktc::DeflectionResult d = ktc::deflection(disks, 1.0, 0.5);
  const double expected = ktc::pi - 2 * std::asin(0.5);
  std::printf("chi = %.17g (expected %.17g)\n", d.chi, expected);

  const ktc::TransportResult t = ktc::first_order_transport(disks, 2.0);  // η, κ, nD with errors
  const double eta = 0.5 * std::sqrt(2.0 / ktc::pi);
  std::printf("eta = %.17g (expected %.17g)\n", t.eta, eta);

  const ktc::VirialCoefficient b2 = ktc::second_virial(disks, 1.0), b3 = ktc::third_virial(disks, 1.0);
  const double ratio = 4.0 / 3 - std::sqrt(3.0) / ktc::pi;
  std::printf("B3/B2^2 = %.17g (expected %.17g)\n", b3.value / (b2.value * b2.value), ratio);

  // Lucy's 2D potential, Table 4 temperatures through one shared cross-section table.
  const ktc::Potential lucy = ktc::parse_potential("lucy");
  const auto rows = ktc::first_order_transport(lucy, {0.01, 1.0, 10.0});
  std::printf("Lucy eta(1) = %.12g +- %.1e (%s)\n", rows[1].eta, rows[1].eta_error, ktc::to_string(rows[1].status));

  const bool ok = std::abs(d.chi - expected) < 1e-14 && std::abs(t.eta / eta - 1) < 1e-10 &&
                  std::abs(b3.value / (b2.value * b2.value) - ratio) < 1e-10 && rows[1].status == ktc::Status::ok &&
                  std::abs(rows[1].eta - 1.2136622672) < 1e-9;
  return ok ? 0 : 1;
}
