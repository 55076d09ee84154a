#pragma once
/// \file error.hpp
/// Errors and numerical status codes.
///
/// Convention (docs/design.md, "Errors and status"): bad input throws `ktc::InvalidArgument`, whose message names the
/// function, the argument and the offending value. A numerical result that failed to converge is
/// *not* an exception: it carries a `Status` the caller must read.
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ktc {

/// Base of every exception thrown by ktc.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: names the function, the argument and its value.
class InvalidArgument : public Error {
 public:
  /// One refusal's parts: the message is "function: invalid argument argument = value (why)".
  struct Refusal {
    std::string function, argument, value, why;
    std::string text() const;
  };
  InvalidArgument(const std::string& function, const std::string& argument, const std::string& value,
                  const std::string& why);
  /// Several refusals as one (check_all): the first's function and argument, and every refusal
  /// they hold, each once in order, joined by "; " (a later one of the same function without its
  /// name again). At least one.
  explicit InvalidArgument(const std::vector<InvalidArgument>& refusals);
  const std::string& function() const noexcept { return parts_.front().function; }
  const std::string& argument() const noexcept { return parts_.front().argument; }
  /// The single refusals this one holds (itself alone unless it joins several), each a whole message.
  const std::vector<std::string>& refusals() const noexcept { return refusals_; }
  /// The same refusals with each argument as `spell` writes it: a front end names an options
  /// field ("opt.t_max") by its own spelling ("--t-max", "t_max"; ktc::option_key).
  InvalidArgument spelled(const std::function<std::string(const std::string&)>& spell) const;

 private:
  explicit InvalidArgument(std::vector<Refusal> parts);
  InvalidArgument(std::vector<Refusal> distinct_parts, int);  ///< parts already distinct (the tag: no dedup)
  std::vector<Refusal> parts_;
  std::vector<std::string> refusals_;
};

/// Runs every check (each may throw InvalidArgument) and throws what they refused all at once: one
/// refusal as it is, several as one InvalidArgument joining them — a request with a bad time step
/// and a bad correlation time hears of both, not of the second only once the first is fixed. A check
/// that needs another to pass first (a time step against a valid state) belongs after it in the
/// same callable.
void check_all(const std::vector<std::function<void()>>& checks);

/// Formats a double for error messages (shortest round-trip form, "nan", "inf").
std::string format_value(double x);

/// Throws InvalidArgument unless x is finite and > 0.
void require_positive(const char* function, const char* argument, double x);
/// Throws InvalidArgument unless x is finite and >= 0.
void require_nonnegative(const char* function, const char* argument, double x);
/// Throws InvalidArgument unless x is a relative tolerance: finite, > 0 and < 1.
void require_relative_tolerance(const char* function, const char* argument, double x);
/// Throws InvalidArgument unless x is finite.
void require_finite(const char* function, const char* argument, double x);
/// Throws InvalidArgument unless the space dimension `dim` is 2 or 3 (`argument` names it).
void require_dimension(const std::string& function, int dim, const char* argument = "dim");
/// Throws InvalidArgument unless the index (an order, an lmax, a size) is in [1, highest].
void require_index(const std::string& function, const char* argument, int value, int highest);

/// Outcome of a numerical computation.
enum class Status {
  ok,              ///< converged to the requested tolerance
  max_intervals,   ///< adaptive quadrature ran out of subintervals; error estimate exceeds tolerance
  max_iterations,  ///< an iteration (root finder) hit its limit
  budget_exhausted,  ///< the work budget (ktc/core/budget.hpp) ran out: best value, honest error, not converged
  orbiting,        ///< attractive potential: the trajectory orbits (double turning point); χ diverges
  degenerate,      ///< the quantity is ill defined at this point (e.g. b = 0 with E = φ(0))
  missed_root,     ///< a consistency check found a turning point the root search had missed
  inaccurate,      ///< the stated error exceeds the value (or the requested tolerance) by orders of magnitude
  unstable,        ///< a simulation left its sane range (non-finite state, energy drift, temperature off target)
  interrupted,     ///< stopped by a signal or a caller's request (ktc/core/interrupt.hpp) before it finished
  last = interrupted,  ///< the last status (for iteration over all of them)
};

/// Short lowercase name of a status ("ok", "max_intervals", ...).
const char* to_string(Status s) noexcept;
/// The status named `name` (the spelling of to_string); throws InvalidArgument for any other text.
Status status_from_string(const std::string& name);

/// How many times the larger of |value| and the tolerance a stated error may be before the
/// result is Status::inaccurate (docs/design.md, "Results, errors and status").
inline constexpr double inaccurate_factor = 1e3;

/// An ok `s` becomes Status::inaccurate when value or error is not finite, or the error exceeds
/// inaccurate_factor · max(|value|, tolerance) — an error orders of magnitude beyond both the value
/// and the tolerance asked for; any other `s` is returned as it is (it already says why). The rule
/// a result applies before it reports ok.
Status check_error(Status s, double value, double error, double tolerance = 0);

/// Whether a stage that ended with `s` still states an honest error estimate for what it computed:
/// ok, and the limits that stop refinement early but keep their estimate (max_intervals,
/// budget_exhausted). The others (a failed root, orbiting, degenerate, unstable, ...) leave the
/// error unknown.
constexpr bool states_its_error(Status s) noexcept {
  return s == Status::ok || s == Status::max_intervals || s == Status::budget_exhausted;
}

/// The status of one final value (η, κ, nD, a mixture's 𝒟_ij, ...) whose stages ended with `stage`
/// (docs/design.md, "Results, errors and status"). A sub-step that reached a limit but stated its
/// error (states_its_error) has its share in the value's propagated `error`; when that error meets
/// `tolerance`·|value| the limit did not matter and the value is ok. Otherwise the value keeps the
/// stage's status, and a stage that ended ok is judged by check_error. So each value carries its own
/// status: a limit reached for one coefficient's uncontrolled integrals does not condemn the others.
Status value_status(Status stage, double value, double error, double tolerance);

/// check_error for an angle (a deflection χ, in radians), whose scale is not its value's size: an
/// error beyond the angle itself, or beyond π (it then says nothing about the direction), is
/// inaccurate unless it is within inaccurate_factor · tolerance — an ok `s` becomes
/// Status::inaccurate when check_error says so or error > max(min(|angle|, π), inaccurate_factor ·
/// tolerance). E.g. χ = 2.09 ± 5.5 at E = 10⁻³⁰ (check_error alone passes it: 5.5 < 10³ · 2.09).
Status check_angle_error(Status s, double angle, double error, double tolerance);

/// The worse (more severe) of two statuses; ok is the best.
constexpr Status worst(Status a, Status b) noexcept { return static_cast<int>(a) >= static_cast<int>(b) ? a : b; }

}  // namespace ktc
