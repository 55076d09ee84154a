#include <ktc/sph/scaling.hpp>

#include <cmath>

namespace ktc {

double scale_factor(Quantity q, int dim, double h) {
  require_dimension("scale_factor", dim);
  require_positive("scale_factor", "h", h);
  const double D = dim;
  double p = 0;  // the power of h
  switch (q) {
    case Quantity::time: p = 0; break;
    case Quantity::length: p = 1; break;
    case Quantity::velocity: p = 1; break;
    case Quantity::mass: p = -D - 2; break;
    case Quantity::energy: p = -D; break;
    case Quantity::temperature: p = -D; break;
    case Quantity::force: p = -D - 1; break;
    case Quantity::volume: p = D; break;
    case Quantity::number_density: p = -D; break;
    case Quantity::pressure: p = -2 * D; break;
    case Quantity::viscosity: p = -2 * D; break;
    case Quantity::conductivity: p = 2 - D; break;
    case Quantity::density_diffusion: p = 2 - D; break;
    case Quantity::second_virial: p = D; break;
    case Quantity::third_virial: p = 2 * D; break;
  }
  return std::pow(h, p);
}

}  // namespace ktc
