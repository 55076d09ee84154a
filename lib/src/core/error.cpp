#include "ktc/core/error.hpp"
#include "ktc/core/constants.hpp"
#include "ktc/core/interrupt.hpp"
#include "ktc/core/parallel.hpp"
#include "core/enum_names.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace ktc {

std::string InvalidArgument::Refusal::text() const {
  return function + ": invalid argument " + argument + " = " + value + " (" + why + ")";
}

InvalidArgument::InvalidArgument(const std::string& function, const std::string& argument,
                                 const std::string& value, const std::string& why)
    : InvalidArgument(std::vector<Refusal>{{function, argument, value, why}}) {}

namespace {
/// Every single refusal of `all`, each once (by its text), in order.
std::vector<InvalidArgument::Refusal> distinct(const std::vector<InvalidArgument::Refusal>& all) {
  if (all.empty()) throw std::logic_error("InvalidArgument: no refusal to join");
  std::vector<InvalidArgument::Refusal> out;
  std::vector<std::string> seen;
  for (const InvalidArgument::Refusal& r : all)
    if (std::find(seen.begin(), seen.end(), r.text()) == seen.end()) seen.push_back(r.text()), out.push_back(r);
  return out;
}

/// The refusals joined by "; ", a later one of `function` without its name again.
std::string joined(const std::vector<std::string>& refusals, const std::string& function) {
  std::string m;
  const std::string own = function + ": ";
  for (const std::string& r : refusals)
    m += m.empty() ? r : "; " + (r.compare(0, own.size(), own) == 0 ? r.substr(own.size()) : r);
  return m;
}

std::vector<std::string> texts(const std::vector<InvalidArgument::Refusal>& parts) {
  std::vector<std::string> out;
  for (const InvalidArgument::Refusal& r : parts) out.push_back(r.text());
  return out;
}
}  // namespace

InvalidArgument::InvalidArgument(std::vector<Refusal> parts) : InvalidArgument(distinct(parts), 0) {}

InvalidArgument::InvalidArgument(std::vector<Refusal> distinct_parts, int)
    : Error(joined(texts(distinct_parts), distinct_parts.front().function)),
      parts_(std::move(distinct_parts)),
      refusals_(texts(parts_)) {}

InvalidArgument::InvalidArgument(const std::vector<InvalidArgument>& all)
    : InvalidArgument([&all] {
        std::vector<Refusal> parts;
        for (const InvalidArgument& e : all) parts.insert(parts.end(), e.parts_.begin(), e.parts_.end());
        return parts;
      }()) {}

InvalidArgument InvalidArgument::spelled(const std::function<std::string(const std::string&)>& spell) const {
  std::vector<Refusal> parts = parts_;
  for (Refusal& r : parts) r.argument = spell(r.argument);
  return InvalidArgument(std::move(parts));
}

void check_all(const std::vector<std::function<void()>>& checks) {
  std::vector<InvalidArgument> refused;
  for (const auto& check : checks) {
    try {
      check();
    } catch (const InvalidArgument& e) {
      refused.push_back(e);
    }
  }
  if (refused.size() == 1) throw refused.front();
  if (!refused.empty()) throw InvalidArgument(refused);
}

std::string format_value(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

void require_finite(const char* function, const char* argument, double x) {
  if (!std::isfinite(x)) throw InvalidArgument(function, argument, format_value(x), "must be finite");
}

void require_positive(const char* function, const char* argument, double x) {
  if (!std::isfinite(x) || !(x > 0))
    throw InvalidArgument(function, argument, format_value(x), "must be finite and > 0");
}

void require_relative_tolerance(const char* function, const char* argument, double x) {
  if (!std::isfinite(x) || !(x > 0) || !(x < 1))
    throw InvalidArgument(function, argument, format_value(x), "a relative tolerance must be in (0, 1)");
}

void require_nonnegative(const char* function, const char* argument, double x) {
  if (!std::isfinite(x) || !(x >= 0))
    throw InvalidArgument(function, argument, format_value(x), "must be finite and >= 0");
}

void require_dimension(const std::string& function, int dim, const char* argument) {
  if (dim != 2 && dim != 3) throw InvalidArgument(function, argument, std::to_string(dim), "must be 2 or 3");
}

void require_index(const std::string& function, const char* argument, int value, int highest) {
  if (value < 1 || value > highest)
    throw InvalidArgument(function, argument, format_value(value), "must be in [1, " + std::to_string(highest) + "]");
}

const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::max_intervals: return "max_intervals";
    case Status::max_iterations: return "max_iterations";
    case Status::budget_exhausted: return "budget_exhausted";
    case Status::orbiting: return "orbiting";
    case Status::degenerate: return "degenerate";
    case Status::missed_root: return "missed_root";
    case Status::inaccurate: return "inaccurate";
    case Status::unstable: return "unstable";
    case Status::interrupted: return "interrupted";
  }
  return "unknown";
}

Status status_from_string(const std::string& name) {
  return detail::enum_from_string("status_from_string", name,
                                  {Status::ok, Status::max_intervals, Status::max_iterations, Status::budget_exhausted,
                                   Status::orbiting, Status::degenerate, Status::missed_root, Status::inaccurate,
                                   Status::unstable, Status::interrupted});
}

Status check_error(Status s, double value, double error, double tolerance) {
  if (s != Status::ok) return s;  // already says why it is not to be trusted
  if (!std::isfinite(value) || !std::isfinite(error)) return Status::inaccurate;
  if (error > inaccurate_factor * std::max(std::abs(value), tolerance)) return Status::inaccurate;
  return s;
}

Status value_status(Status stage, double value, double error, double tolerance) {
  if (stage == Status::ok) return check_error(stage, value, error, tolerance);
  const bool met = std::isfinite(value) && std::isfinite(error) && error <= tolerance * std::abs(value);
  return states_its_error(stage) && met ? Status::ok : stage;
}

Status check_angle_error(Status s, double angle, double error, double tolerance) {
  s = check_error(s, angle, error, tolerance);
  if (s != Status::ok) return s;
  const double scale = std::max(std::min(std::abs(angle), pi), inaccurate_factor * tolerance);
  return error > scale ? Status::inaccurate : s;
}

void validate_threads(const char* function, int threads) {
  if (threads < 1 || threads > max_threads)
    throw InvalidArgument(function, "threads", std::to_string(threads), "must be in 1 … " + std::to_string(max_threads));
}

int default_threads() {
  return static_cast<int>(std::clamp<unsigned>(std::thread::hardware_concurrency(), 1u, static_cast<unsigned>(max_threads)));
}

Interrupted::Interrupted(int signal)
    : Error(signal > 0 ? "interrupted by signal " + std::to_string(signal) : std::string("interrupted")), signal_(signal) {}

void throw_if_interrupted() {
  const int s = detail::interrupt_flag().load(std::memory_order_relaxed);
  if (s >= 0) throw Interrupted(s);
}

}  // namespace ktc
