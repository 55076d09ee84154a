// The spellings of ktc/core/method.hpp's option kinds (the fault suite's kind names).
#include <ktc/core/method.hpp>

namespace ktc {

const char* to_string(OptionKind k) noexcept {
  switch (k) {
    case OptionKind::real: return "real";
    case OptionKind::positive: return "positive";
    case OptionKind::nonnegative: return "nonnegative";
    case OptionKind::count: return "count";
    case OptionKind::whole: return "whole";
    case OptionKind::seed: return "seed";
    case OptionKind::flag: return "flag";
  }
  return "?";
}

}  // namespace ktc
