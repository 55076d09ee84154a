#pragma once
// Shared by the spec-parser and table-file tests: what parsing a spec throws.
#include <ktc/core/error.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <exception>
#include <string>

namespace ktc_test {

/// The message of the InvalidArgument that parsing `spec` throws ("no exception", or the other
/// exception's type, otherwise).
inline std::string spec_error(const std::string& spec) {
  try {
    ktc::parse_potential(spec);
  } catch (const ktc::InvalidArgument& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("another exception: ") + e.what();
  }
  return "no exception";
}

inline bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace ktc_test
