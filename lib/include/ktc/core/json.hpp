#pragma once
/// \file json.hpp
/// The one JSON string escaper (RFC 8259) of ktc's outputs: the apps' `--format json` and any other
/// JSON ktc writes. Text from the user (a path, a spec) reaches it byte for byte, so it must not
/// assume UTF-8: a byte sequence that is not well-formed UTF-8 (RFC 3629: no overlong forms, no
/// surrogates, nothing above U+10FFFF) becomes U+FFFD, written as its six-character escape, and the output
/// is valid UTF-8 and valid JSON whatever the input.
#include <string>

namespace ktc {

/// A JSON string literal for `text`: quotes, backslashes and every control character escaped
/// (the two-character escapes of quote, backslash, backspace, form feed, newline, return and tab,
/// the six-character u00XX escape for the others); well-formed UTF-8 kept as it is; each maximal
/// ill-formed subsequence replaced by U+FFFD's escape (the Unicode standard's "substitution of maximal
/// subparts", as browsers and Python's errors="replace" do).
std::string json_string(const std::string& text);

}  // namespace ktc
