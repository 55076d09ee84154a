#pragma once
/// \file sonine_transport.hpp
/// Chapman–Enskog viscosity, heat conductivity and self-diffusion at Sonine order N = 1 … order,
/// in D = 2 and 3.
///
/// With the bracket matrices b (viscosity, Sonine index α = D/2 + 1), a (conductivity, α = D/2)
/// and d (self-diffusion, α = D/2, the labelled particle's bracket) of ktc/dilute/sonine.hpp, normalised
/// so that b_00 = a_00 = Ω^(2,2) and d_00 = Ω^(1,1), the order-N values are
///
///     η_N = η_1 Ω^(2,2) [b_N^{−1}]_00,     κ_N = κ_1 Ω^(2,2) [a_N^{−1}]_00,
///     (nD)_N = (nD)_1 Ω^(1,1) [d_N^{−1}]_00,
///
/// b_N, a_N, d_N the leading N×N blocks and η_1, κ_1, (nD)_1 the first approximation of ktc/dilute/chapman_enskog.hpp
/// (3D: Chapman & Cowling ch. 7 and 9; 2D: the same variational solution with the 2D Sonine index).
/// The matrices are factored in long double (Cholesky; a bracket matrix that is not positive
/// definite is reported as status degenerate, never inverted). Per order the result carries
///   - the error propagated from the Ω^(l,s) errors, |δ[b^{−1}]_00| ≤ Σ_pq |y_p| δb_pq |y_q|, y = b^{−1}e_0,
///     plus the rounding of the cancelling sums (ε_ld Σ|c Ω|);
///   - the condition number of the diagonally scaled matrix (how far the Sonine basis is from
///     degenerate);
/// (nD's brackets use the odd-l Ω^(l,s), which the γ-pass computes with every other l but does not
/// refine for: η and κ cost what they did, and nD_N carries the propagated, larger error of those
/// Ω — about 1e-5 relative for Lucy at order 11, against 1e-8 changes when they are controlled too);
/// and the sequence is tested for convergence: the converged order is the smallest N ≥ 2 from which
/// every step up to the highest order computed satisfies |x_M − x_{M−1}| ≤ order_tol·|x_M| (one small
/// step is not enough: soft potentials show near-stalls, e.g. Lucy at T = 10 between N = 3 and 4).
#include <ktc/dilute/chapman_enskog.hpp>
#include <ktc/dilute/collision.hpp>
#include <ktc/dilute/sonine.hpp>

#include <vector>

namespace ktc {

/// The highest Sonine order available for a numerically integrated potential (the brackets of
/// order N use Q^(l) up to l = N + 1).
inline constexpr int max_sonine_order = max_cross_section_order - 1;

/// One transport coefficient along the Sonine sequence; index N − 1 holds order N.
struct SonineSequenceResult {
  std::vector<double> value, error, condition;
  int converged_order = 0;     ///< see above; 0 if the last step is still above order_tol
  Status status = Status::ok;  ///< this coefficient's own: degenerate when a bracket matrix is not positive definite
  /// The value at order N (1 ≤ N ≤ size) and its ratio to first order.
  double at(int N) const { return value.at(static_cast<std::size_t>(N - 1)); }
  double ratio(int N) const { return at(N) / value.front(); }
  int orders() const { return static_cast<int>(value.size()); }
};

struct SonineTransportResult {
  double T = 0;
  int dim = 0;
  SonineSequenceResult eta, kappa, nD;
  TransportResult first;  ///< the first approximation from the same Ω (η, κ, and n·D from Ω^(1,1))
  long cross_sections = 0, chi_evaluations = 0, evaluations = 0;
  Status status = Status::ok;
  /// (m/k) κ_N/η_N at order N (4 in 2D and 15/4 in 3D at N = 1).
  double eucken_ratio(int N, double mass = 1, double boltzmann = 1) const {
    return mass / boltzmann * kappa.at(N) / eta.at(N);
  }
};

/// A coefficient taken from its Sonine sequence at `order` (1 … orders), or with order 0 at the
/// converged order N_c, its error then adding the change up to the highest order computed and
/// the last step there (an estimate of the tail): |x_max − x_Nc| + |x_max − x_{max−1}|.
/// Unconverged: the highest order, `converged` false.
///
/// Its `status` is its own (ktc::value_status): the stages' status `stage` (the collision
/// integrals') judged against the propagated part of the error at `tolerance` — a limit a sub-step
/// reached is ok when the value's error still meets the tolerance —, worsened by the sequence's
/// own (degenerate) and by max_iterations when order 0 found no converged order. A row of several
/// values has the worst of theirs.
struct SonineValue {
  double value = 0, error = 0;
  int order = 0;
  bool converged = false;
  Status status = Status::ok;
};
SonineValue sonine_value(const SonineSequenceResult& s, int order = 0, Status stage = Status::ok, double rel_tol = 0);

/// The l and s the brackets of order N need (both kinds).
int sonine_lmax(int dim, int order);
int sonine_smax(int dim, int order);

/// η_N, κ_N, (nD)_N for N = 1 … order from collision integrals that hold l ≤ sonine_lmax, s ≤ sonine_smax
/// (for instance hard_sphere_collision_integrals, any order ≤ SonineBrackets::max_order).
/// `order_tol` is the convergence test's tolerance (between successive orders). Throws InvalidArgument for a bad order
/// or omega without the needed (l, s).
SonineTransportResult sonine_transport(const CollisionIntegralResult& omega, int order, double order_tol = 1e-6,
                                       const CollisionOptions& opt = {});

/// The same at temperature T: one γ-pass over the cross sections serves every Ω^(l,s) needed
/// (1 ≤ order ≤ max_sonine_order); every one of them is controlled to opt.rel_tol.
SonineTransportResult sonine_transport(const Potential& p, double T, int order, double order_tol = 1e-6,
                                       const CollisionOptions& opt = {});

/// The same at many temperatures through one shared cross-section table.
std::vector<SonineTransportResult> sonine_transport(const Potential& p, const std::vector<double>& T, int order,
                                                    double order_tol = 1e-6, const CollisionOptions& opt = {});

/// Which Sonine order a request for η, κ and nD is served at (ktc-viscosity --order, Python's
/// ktc.transport): `order` 1 … max_sonine_order, or 0 for the converged order of each coefficient,
/// searched up to `max_order` with the convergence tolerance `order_tol` (between successive
/// orders; not an accuracy tolerance, which is CollisionOptions::rel_tol).
struct SonineOrderOptions {
  int order = 1;
  int max_order = max_sonine_order;
  double order_tol = 1e-6;
};

/// The options of transport_at_order together (ktc.transport's; ktc::transport_method() describes them).
struct TransportOptions {
  SonineOrderOptions sonine;
  CollisionOptions collision;
};

/// η, κ and nD at the requested order, each with its error, the order it was taken at and its own
/// status (SonineValue: the chain's judged against that value's error at CollisionOptions::rel_tol,
/// max_iterations when order 0 found no converged order for it — its value is then the highest
/// order's). `status` is the worst of the three: a caller that uses only η and κ (an export of
/// them) reads theirs.
struct SonineOrderResult {
  double T = 0;
  SonineValue eta, kappa, nD;
  long cross_sections = 0, chi_evaluations = 0, evaluations = 0;
  Status status = Status::ok;
};

/// The transport coefficients at the requested order at every T: order 1 through
/// first_order_transport (only Ω^(1,1), Ω^(2,2)), any other through the Sonine sequence up to
/// `order`, or up to max_order for order 0. Many temperatures share one cross-section table, one
/// takes the direct path. Throws InvalidArgument for an order or max_order out of range or order_tol ≤ 0.
std::vector<SonineOrderResult> transport_at_order(const Potential& p, const std::vector<double>& T,
                                                  const SonineOrderOptions& order = {},
                                                  const CollisionOptions& opt = {});

/// The pairs (l, s) the brackets of order N use.
std::vector<OmegaIndex> sonine_omega_indices(int dim, int order);

}  // namespace ktc
