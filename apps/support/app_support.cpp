#include "app_support.hpp"
#include "columns.hpp"
#include "suggest_options.hpp"
#include "threads.hpp"

#include <cmath>
#include <cstdio>

#include <ktc/mixture/mixture.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/potential/unit_scales.hpp>

#include <ktc/core/error.hpp>
#include <ktc/core/interrupt.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/core/suggest.hpp>
#include <ktc/version.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <signal.h>
#include <iostream>
#include <sstream>


namespace ktc::app {
namespace {

double parse_number(const std::string& s, const std::string& option) { return parse_real(s, option); }


}  // namespace

std::vector<std::string> split_text(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

int parse_sonine_order(const std::string& text, int highest) {
  const std::vector<std::string> words{"converged"};
  if (ktc::match_word(text, words) || text == "0") return 0;
  double x = 0;
  if (ktc::number_problem(text, x)) {
    const std::string hint = ktc::did_you_mean(text, words);
    throw BadInput("--order: " + ktc::quote_input(text) + " is neither a whole number 1 … " + std::to_string(highest) +
                   " nor converged" + (hint.empty() ? "" : "; " + hint));
  }
  return static_cast<int>(parse_integer(text, "--order", 1, highest));
}

double parse_real(const std::string& text, const std::string& option) {
  double x = 0;
  if (const char* why = ktc::number_problem(text, x))  // the library's one rule for a number in text
    throw BadInput(option + ": " + ktc::quote_input(text) + " is not a finite number (" + why + ")");
  return x;
}

long long parse_integer(const std::string& text, const std::string& option, long long min, long long max) {
  double x = 0;
  if (ktc::number_problem(text, x) || x != std::floor(x))
    throw BadInput(option + ": " + ktc::quote_input(text) + " is not a whole number");
  constexpr double exact = 9007199254740992.0;  // 2^53: beyond it a double is not every integer
  long long v = 0;
  if (text.find_first_of(".eE") == std::string::npos) {  // plain digits: exact, range-checked
    errno = 0;
    v = std::strtoll(text.c_str(), nullptr, 10);
    if (errno == ERANGE) throw BadInput(option + ": " + text + " is out of range");
  } else {
    if (std::abs(x) > exact) throw BadInput(option + ": " + text + " is out of range");
    v = static_cast<long long>(x);
  }
  if (v < min || v > max) throw BadInput(option + ": " + text + " is out of range");
  return v;
}

unsigned long long parse_unsigned(const std::string& text, const std::string& option) {
  if (text.find('-') != std::string::npos) throw BadInput(option + ": " + ktc::quote_input(text) + " must not be negative");
  if (text.find_first_of(".eE") != std::string::npos)
    return static_cast<unsigned long long>(parse_integer(text, option, 0, std::numeric_limits<long long>::max()));
  if (text.empty() || text.find_first_not_of("0123456789+") != std::string::npos)
    throw BadInput(option + ": " + ktc::quote_input(text) + " is not a whole number");
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) throw BadInput(option + ": " + text + " is out of range");
  return v;
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  if (text.empty()) throw BadInput(option + ": empty list");
  std::vector<double> out;
  if (text.find(':') != std::string::npos) {
    auto parts = split_text(text, ':');
    bool geometric = false;
    if (!parts.empty() && parts[0] == "log") {
      geometric = true;
      parts.erase(parts.begin());
    }
    if (parts.size() != 3)
      throw BadInput(option + ": range " + ktc::quote_input(text) + " must be start:stop:n or log:start:stop:n");
    const double a = parse_number(parts[0], option), b = parse_number(parts[1], option);
    const double nd = parse_number(parts[2], option);
    if (nd < 1 || nd != std::floor(nd) || nd > 1e7)
      throw BadInput(option + ": range " + ktc::quote_input(text) + " needs a whole number of points n >= 1");
    const long n = static_cast<long>(nd);
    if (geometric && !(a > 0 && b > 0)) throw BadInput(option + ": log range " + ktc::quote_input(text) + " needs start, stop > 0");
    for (long i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
      out.push_back(geometric ? a * std::pow(b / a, f) : a + (b - a) * f);
    }
    if (n > 1) out.back() = b;
    return out;
  }
  for (const auto& item : split_text(text, ',')) out.push_back(parse_number(item, option));
  return out;
}

std::string help_value(double x) {
  std::string text = ktc::format_value(x);
  const std::size_t e = text.find('e');
  if (e == std::string::npos) return text;
  std::size_t digits = e + 1;
  const bool negative = digits < text.size() && text[digits] == '-';
  if (digits < text.size() && (text[digits] == '+' || negative)) ++digits;
  while (digits + 1 < text.size() && text[digits] == '0') ++digits;
  return text.substr(0, e + 1) + (negative ? "-" : "") + text.substr(digits);
}


}  // namespace ktc::app
