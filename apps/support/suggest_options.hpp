#pragma once
// "Did you mean" for the command line: an option or a subcommand that the app does not have is
// named with the closest of the app's own (ktc::closest_words, the library's one rule).
#include <CLI/CLI.hpp>

#include <string>

namespace ktc::app {

/// The one-line message of a CLI11 parse error of `prog`: when the command line has an option the
/// app (or the subcommand it is in) does not take, or a word that is not one of its subcommands,
/// "--temp is not an option of ktc-viscosity; did you mean --T?"; otherwise CLI11's own message.
std::string parse_error_message(const std::string& prog, const CLI::App& cli, const CLI::ParseError& e, int argc,
                                char** argv);

}  // namespace ktc::app
