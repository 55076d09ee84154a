// The multiple-tau correlator: see ktc/md/correlator.hpp.
#include <ktc/md/correlator.hpp>

#include <ktc/core/error.hpp>

#include <algorithm>

namespace ktc {

MultipleTauCorrelator::MultipleTauCorrelator(std::size_t channels, std::size_t max_lag, Kind kind, int points,
                                             int averaging)
    : channels_(channels), kind_(kind), p_(points), m_(averaging) {
  const char* fn = "MultipleTauCorrelator";
  if (channels == 0) throw InvalidArgument(fn, "channels", "0", "must be ≥ 1");
  if (points < 2 || points % 2) throw InvalidArgument(fn, "points", format_value(points), "must be even and ≥ 2");
  if (averaging < 2 || points % averaging)
    throw InvalidArgument(fn, "averaging", format_value(averaging), "must be ≥ 2 and divide points");
  std::size_t levels = 1;
  for (double top = p_ - 1; top < static_cast<double>(max_lag); top *= m_) ++levels;
  levels_.resize(levels);
  for (Level& l : levels_) {
    l.ring.assign(static_cast<std::size_t>(p_) * channels_, 0.0);
    l.acc.assign(channels_, 0.0);
    l.sum.assign(static_cast<std::size_t>(p_), 0.0);
    l.count.assign(static_cast<std::size_t>(p_), 0);
  }
}

void MultipleTauCorrelator::add(const double* sample) {
  ++samples_;
  push(0, sample);
}

void MultipleTauCorrelator::push(std::size_t k, const double* x) {
  Level& l = levels_[k];
  const std::size_t p = static_cast<std::size_t>(p_), C = channels_;
  std::copy(x, x + C, l.ring.begin() + static_cast<std::ptrdiff_t>(l.head * C));
  l.filled = std::min(l.filled + 1, p);
  for (std::size_t j = first_index(k); j < l.filled; ++j) {
    const double* y = &l.ring[((l.head + p - j) % p) * C];
    double s = 0;
    if (kind_ == Kind::product)
      for (std::size_t c = 0; c < C; ++c) s += x[c] * y[c];
    else
      for (std::size_t c = 0; c < C; ++c) s += (x[c] - y[c]) * (x[c] - y[c]);
    l.sum[j] += s;
    ++l.count[j];
  }
  l.head = (l.head + 1) % p;
  if (k + 1 == levels_.size()) return;
  for (std::size_t c = 0; c < C; ++c) l.acc[c] += x[c];
  if (++l.nacc < m_) return;
  for (double& a : l.acc) a /= m_;
  push(k + 1, l.acc.data());
  std::fill(l.acc.begin(), l.acc.end(), 0.0);
  l.nacc = 0;
}

std::vector<double> MultipleTauCorrelator::lags() const {
  std::vector<double> out;
  double scale = 1;
  for (std::size_t k = 0; k < levels_.size(); ++k, scale *= m_)
    for (std::size_t j = first_index(k); j < static_cast<std::size_t>(p_); ++j)
      if (levels_[k].count[j] > 0) out.push_back(static_cast<double>(j) * scale);
  return out;
}

std::vector<double> MultipleTauCorrelator::values() const {
  std::vector<double> out;
  for (std::size_t k = 0; k < levels_.size(); ++k)
    for (std::size_t j = first_index(k); j < static_cast<std::size_t>(p_); ++j)
      if (levels_[k].count[j] > 0) out.push_back(levels_[k].sum[j] / static_cast<double>(levels_[k].count[j]));
  return out;
}

std::vector<double> running_integral(const std::vector<double>& t, const std::vector<double>& c) {
  if (t.size() != c.size()) throw InvalidArgument("running_integral", "c", format_value(static_cast<double>(c.size())), "must have one value per time");
  std::vector<double> out(t.size(), 0.0);
  for (std::size_t k = 1; k < t.size(); ++k) out[k] = out[k - 1] + 0.5 * (t[k] - t[k - 1]) * (c[k] + c[k - 1]);
  return out;
}

}  // namespace ktc
