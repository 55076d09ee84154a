#pragma once
// What the apps' run loop (app_run.cpp) and their table output (table_output.cpp) share: the
// command line and the tolerance the JSON meta reports, and the signal that stdout's reader has
// gone. Internal to apps/support.
#include <string>

namespace ktc::app::detail {

/// Thrown when stdout's reader has gone (fail_stdout); run() ends the app quietly.
struct ReaderGone {};

/// The app's command line, as run() was given it.
std::string& command_line();
/// The run's --rtol / --tol as record_tolerance() was told it ("" when none).
std::string& recorded_tolerance();

}  // namespace ktc::app::detail
