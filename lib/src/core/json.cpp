// The JSON string escaper: see ktc/core/json.hpp.
#include <ktc/core/json.hpp>

#include <cstdio>

namespace ktc {

namespace {

/// The second byte's range of a lead byte (RFC 3629's table; later bytes are 80–BF), and the
/// sequence's length; 0 for a byte that cannot start one.
struct Lead {
  int length;
  unsigned char lo, hi;
};

Lead lead(unsigned char b) {
  if (b >= 0xC2 && b <= 0xDF) return {2, 0x80, 0xBF};
  if (b == 0xE0) return {3, 0xA0, 0xBF};
  if (b == 0xED) return {3, 0x80, 0x9F};  // not the surrogates U+D800 … U+DFFF
  if (b >= 0xE1 && b <= 0xEF) return {3, 0x80, 0xBF};
  if (b == 0xF0) return {4, 0x90, 0xBF};
  if (b >= 0xF1 && b <= 0xF3) return {4, 0x80, 0xBF};
  if (b == 0xF4) return {4, 0x80, 0x8F};  // not beyond U+10FFFF
  return {0, 0, 0};
}

/// The length of the well-formed sequence at s[i] (≥ 2), or of its maximal ill-formed prefix
/// negated (−1 … −3): the bytes one U+FFFD stands for.
int sequence(const std::string& s, std::size_t i) {
  const Lead l = lead(static_cast<unsigned char>(s[i]));
  if (l.length == 0) return -1;
  for (int k = 1; k < l.length; ++k) {
    if (i + k >= s.size()) return -k;
    const auto b = static_cast<unsigned char>(s[i + k]);
    const bool in = k == 1 ? (b >= l.lo && b <= l.hi) : (b >= 0x80 && b <= 0xBF);
    if (!in) return -k;
  }
  return l.length;
}

void escape_ascii(char c, std::string& out) {
  switch (c) {
    case '"': out += "\\\""; return;
    case '\\': out += "\\\\"; return;
    case '\b': out += "\\b"; return;
    case '\f': out += "\\f"; return;
    case '\n': out += "\\n"; return;
    case '\r': out += "\\r"; return;
    case '\t': out += "\\t"; return;
    default: break;
  }
  if (static_cast<unsigned char>(c) >= 0x20) {
    out += c;
    return;
  }
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
  out += buf;
}

}  // namespace

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    if (static_cast<unsigned char>(text[i]) < 0x80) {
      escape_ascii(text[i++], out);
      continue;
    }
    const int n = sequence(text, i);
    if (n > 0) out.append(text, i, static_cast<std::size_t>(n));
    else out += "\\ufffd";
    i += static_cast<std::size_t>(n > 0 ? n : -n);
  }
  return out + "\"";
}

}  // namespace ktc
