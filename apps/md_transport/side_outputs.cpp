// Green–Kubo's --running file (side_outputs.hpp).
#include "side_outputs.hpp"

#include <cerrno>
#include <cstring>
#include <limits>

namespace mdt {

void SideOutputs<ktc::GreenKuboResult>::add(CLI::App& sub) {
  ktc::app::option(sub, "--running", running, "write the running integrals against the cut-off time to this csv file");
}

void SideOutputs<ktc::GreenKuboResult>::open() {
  if (running.empty()) return;
  out.emplace(running, std::ios::trunc);
  if (!*out) throw BadInput("--running: cannot write " + running + " (" + std::strerror(errno) + ")");
  out->precision(10);
  *out << "rho,T,t,eta,eta_error,kappa,kappa_error,D,D_error,eta_acf,kappa_acf,vacf\n";
}

void SideOutputs<ktc::GreenKuboResult>::write(const StatePoint& sp, const ktc::GreenKuboResult& r) {
  if (!out) return;
  for (std::size_t k = 0; k < r.eta_t.t.size(); ++k) {
    const bool d = !r.D_t.t.empty();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    *out << sp.rho << ',' << sp.T << ',' << r.eta_t.t[k] << ',' << r.eta_t.integral[k] << ',' << r.eta_t.integral_error[k] << ','
         << r.kappa_t.integral[k] << ',' << r.kappa_t.integral_error[k] << ',' << (d ? r.D_t.integral[k] : nan) << ','
         << (d ? r.D_t.integral_error[k] : nan) << ',' << r.eta_t.acf[k] << ',' << r.kappa_t.acf[k] << ',' << (d ? r.D_t.acf[k] : nan) << '\n';
  }
}

void SideOutputs<ktc::GreenKuboResult>::close() {
  if (out && !out->flush()) ktc::app::fail_write("--running " + running);
}

}  // namespace mdt
