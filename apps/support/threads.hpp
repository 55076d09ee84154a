#pragma once
// --threads, one rule for every app (docs/apps.md, "Threads"): the library's one default
// (ktc::default_threads(): every core), 1 … ktc::max_threads; results do not depend on it.
#include <CLI/CLI.hpp>

namespace ktc::app {

/// Registers --threads on `cli`, sets `threads` to the default and states it in the help. The
/// app validates the value with ktc::validate_threads (the library's message).
CLI::Option* add_threads_option(CLI::App& cli, int& threads);

}  // namespace ktc::app
