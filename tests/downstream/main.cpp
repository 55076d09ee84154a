// A downstream program: χ for hard disks must be π − 2 arcsin(b/σ).
#include <ktc/scattering.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const ktc::Potential disks = ktc::HardSphere(2, 1.0);
  const ktc::Deflection d = ktc::deflection(disks, 1.0, 0.5);
  const double expected = ktc::pi - 2 * std::asin(0.5);
  std::printf("chi = %.17g (expected %.17g)\n", d.chi, expected);
  return std::abs(d.chi - expected) < 1e-14 ? 0 : 1;
}
