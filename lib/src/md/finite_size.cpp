// The Yeh–Hummer finite-size correction of D (ktc/md/finite_size.hpp).
#include <ktc/core/constants.hpp>
#include <ktc/core/error.hpp>
#include <ktc/md/finite_size.hpp>

#include <cmath>
#include <string>

namespace ktc {

YehHummerResult yeh_hummer(double D_L, double D_L_error, double eta, double eta_error, double kT, double L, int dim,
                           double elongation) {
  const char* fn = "yeh_hummer";
  if (dim == 2)
    throw InvalidArgument(fn, "dim", "2",
                          "no D∞ in two dimensions: the self-diffusion coefficient diverges like ln L (the VACF's 1/t "
                          "tail); report D with its box");
  if (dim != 3) throw InvalidArgument(fn, "dim", std::to_string(dim), "the correction is for a 3D cubic box");
  if (elongation != 1)
    throw InvalidArgument(fn, "elongation", format_value(elongation),
                          "the box must be cubic: ξ = 2.837297 is the cubic lattice's constant");
  require_finite(fn, "D_L", D_L);
  require_nonnegative(fn, "D_L_error", D_L_error);
  require_positive(fn, "eta", eta);
  require_nonnegative(fn, "eta_error", eta_error);
  require_positive(fn, "kT", kT);
  require_positive(fn, "L", L);
  YehHummerResult r;
  r.correction = yeh_hummer_xi * kT / (6 * pi * eta * L);  // Yeh & Hummer 2004
  r.correction_error = r.correction * eta_error / eta;
  r.D = D_L + r.correction;
  r.D_error = std::hypot(D_L_error, r.correction_error);
  return r;
}

}  // namespace ktc
