// The JSON string escaper (ktc/core/json.hpp): RFC 8259 escapes, and well-formed UTF-8 whatever the input.
#include <ktc/core/json.hpp>

#include <catch2/catch.hpp>

#include <string>

TEST_CASE("json_string: quotes, backslashes and control characters escaped", "[json]") {
  CHECK(ktc::json_string("a\"b\\c") == "\"a\\\"b\\\\c\"");
  CHECK(ktc::json_string("\n\t\x01") == "\"\\n\\t\\u0001\"");
  CHECK(ktc::json_string(std::string("a\0b", 3)) == "\"a\\u0000b\"");
}

TEST_CASE("json_string: well-formed UTF-8 kept, each ill-formed part one U+FFFD", "[json][faults]") {
  CHECK(ktc::json_string("φ σ €") == "\"φ σ €\"");
  CHECK(ktc::json_string("\xF0\x9F\x98\x80") == "\"\xF0\x9F\x98\x80\"");  // U+1F600, four bytes
  // issue 31 (j): a path with the bytes ff c3 went into the JSON as it was
  CHECK(ktc::json_string("t\xFF\xC3.txt") == "\"t\\ufffd\\ufffd.txt\"");
  CHECK(ktc::json_string("\xC0\xAF") == "\"\\ufffd\\ufffd\"");          // an overlong '/' (C0 never leads)
  CHECK(ktc::json_string("\xED\xA0\x80") == "\"\\ufffd\\ufffd\\ufffd\"");  // a surrogate, U+D800
  CHECK(ktc::json_string("\xF4\x90\x80\x80") == "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // beyond U+10FFFF
  CHECK(ktc::json_string("\xE2\x82") == "\"\\ufffd\"");                 // truncated: one maximal part
  CHECK(ktc::json_string("\xE2\x82x") == "\"\\ufffdx\"");
  CHECK(ktc::json_string("\x80") == "\"\\ufffd\"");                     // a lone continuation byte
}
