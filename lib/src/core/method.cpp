// The spellings of ktc/core/method.hpp's option kinds (the fault suite's kind names) and column spans.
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
    case OptionKind::text: return "text";
  }
  return "?";
}

const char* to_string(ColumnSpan s) noexcept {
  switch (s) {
    case ColumnSpan::one: return "one";
    case ColumnSpan::species: return "species";
    case ColumnSpan::pairs: return "pairs";
    case ColumnSpan::ordered_pairs: return "ordered_pairs";
    case ColumnSpan::all_pairs: return "all_pairs";
    case ColumnSpan::binary: return "binary";
  }
  return "?";
}

}  // namespace ktc
