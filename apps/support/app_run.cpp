#include "app_support.hpp"
#include "run_state.hpp"
#include "columns.hpp"
#include "method_options.hpp"
#include "suggest_options.hpp"
#include "threads.hpp"

#include <cmath>
#include <cstdio>

#include <ktc/mixture/mixture.hpp>
#include <ktc/potential/potential_spec.hpp>
#include <ktc/potential/unit_scales.hpp>

#include <ktc/core/error.hpp>
#include <ktc/core/interrupt.hpp>
#include <ktc/core/method.hpp>
#include <ktc/methods.hpp>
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

namespace detail {

std::string& command_line() {
  static std::string c;
  return c;
}

std::string& recorded_tolerance() {  // the run's --rtol / --tol, for the JSON meta
  static std::string t;
  return t;
}

}  // namespace detail

void Outcome::add(Status s, const std::string& why) {
  if (s == Status::ok) return;
  if (ok) reason = why.empty() ? std::string(ktc::to_string(s)) : why;
  ok = false;
}

std::string Outcome::warning(const std::string& what) const { return reason.empty() ? what : what + ": " + reason; }

namespace {
/// An InvalidArgument's argument as the apps name it: a described key as its app option
/// (--order-tol for tol), another options field as --key, anything else as it is.
std::string app_spelling(const std::string& argument) {
  const std::string key = ktc::option_key(argument);
  if (const auto described = ktc::app_option_for_key(key)) return *described;
  return key == argument ? argument : ktc::app_option_name(key);
}

/// A message on one line, whatever text of the user's it quotes (the exit-status convention).
std::string one_line(std::string m) {
  std::replace(m.begin(), m.end(), '\n', ' ');
  std::replace(m.begin(), m.end(), '\r', ' ');
  return m;
}

/// SIGINT/SIGTERM ask the computation to stop (ktc/core/interrupt.hpp); a second one acts at once.
extern "C" void on_stop_signal(int sig) {
  ktc::request_interrupt(sig);
  std::signal(sig, SIG_DFL);
}

/// SIGPIPE is caught, not ignored: a write to a pipe without a reader then fails with EPIPE
/// (fail_stdout), and a program the app starts (LAMMPS) gets the default action back at exec.
extern "C" void on_broken_pipe(int) {}

void install_stop_handlers() {
  struct sigaction a {};
  a.sa_handler = on_stop_signal;
  sigemptyset(&a.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) sigaction(sig, &a, nullptr);
  a.sa_handler = on_broken_pipe;
  sigaction(SIGPIPE, &a, nullptr);
}
}  // namespace

int run(const std::string& prog, CLI::App& cli, int argc, char** argv, const std::function<int()>& body) {
  install_stop_handlers();
  detail::command_line().clear();
  for (int i = 0; i < argc; ++i) detail::command_line() += (i ? " " : "") + std::string(argv[i]);
  cli.set_version_flag("--version", std::string(prog) + " (ktc) " + ktc::version_string);
  add_columns_option(cli);  // every app's tables (columns.cpp)
  try {
    try {
      cli.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << cli.help();
      return exit_ok;
    } catch (const CLI::CallForVersion& v) {
      std::cout << v.what() << "\n";
      return exit_ok;
    } catch (const CLI::ParseError& e) {
      std::cerr << prog << ": error: " << one_line(parse_error_message(prog, cli, e, argc, argv)) << " (see --help)\n";
      return exit_bad_input;
    }
    return body();
  } catch (const detail::ReaderGone&) {  // stdout's reader closed the pipe: nothing to say to anyone
    return exit_failed;
  } catch (const BadInput& e) {
    std::cerr << prog << ": error: " << one_line(e.what()) << "\n";
    return exit_bad_input;
  } catch (const ktc::InvalidArgument& e) {  // an options field named as this app's option
    std::cerr << prog << ": error: " << one_line(e.spelled(app_spelling).what()) << "\n";
    return exit_bad_input;
  } catch (const ktc::Interrupted& e) {
    clear_progress_line();
    std::cerr << prog << ": " << (e.signal() == SIGINT ? "interrupted by SIGINT" : e.signal() == SIGTERM ? "interrupted by SIGTERM" : "interrupted")
              << " (no result)\n";
    return exit_failed;
  } catch (const std::exception& e) {  // ktc::Error and the rest: no result to print
    std::cerr << prog << ": failed: " << one_line(e.what()) << "\n";
    return exit_failed;
  }
}

int finish(const std::string& prog, const Table& t, Format f, bool ok, const std::string& warning) {
  print(t, f);
  return conclude(prog, ok, warning);
}

int conclude(const std::string& prog, bool ok, const std::string& warning) {
  if (!ok) std::fprintf(stderr, "%s: warning: %s\n", prog.c_str(), one_line(warning).c_str());
  return ok ? exit_ok : exit_not_converged;
}

}  // namespace ktc::app
