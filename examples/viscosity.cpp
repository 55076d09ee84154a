// The C++ API from an installed ktc (find_package(ktc) in CMake; see tests/downstream): Lucy's
// converged viscosity at kT = 1 with its error, Sonine order and status.
#include <ktc/potential/potential.hpp>
#include <ktc/dilute/sonine_transport.hpp>

#include <cstdio>

int main() {
  const ktc::SonineTransportResult r = ktc::sonine_transport(ktc::Lucy(2), 1.0, ktc::max_sonine_order);
  const ktc::SonineValue eta = ktc::sonine_value(r.eta);
  std::printf("eta = %.10g ± %.2g (Sonine order %d, %s)\n", eta.value, eta.error, eta.order, ktc::to_string(r.status));
  return r.status == ktc::Status::ok ? 0 : 3;
}
