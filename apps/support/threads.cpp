// --threads: see threads.hpp.
#include "threads.hpp"

#include "app_support.hpp"

#include <ktc/core/parallel.hpp>

#include <string>

namespace ktc::app {

CLI::Option* add_threads_option(CLI::App& cli, int& threads) {
  threads = ktc::default_threads();
  return option(cli, "--threads", threads,
                "worker threads, 1 … " + std::to_string(ktc::max_threads) +
                    " (default: all cores; the results do not depend on it)");
}

}  // namespace ktc::app
