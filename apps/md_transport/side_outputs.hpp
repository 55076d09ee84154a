#pragma once
// Side files a method's subcommand writes beside its table. The primary template writes none;
// Green–Kubo's --running (the running integrals against the cut-off) is its specialisation. A
// side file is the app's (the library's result holds what it writes).
#include "md_options.hpp"

#include <ktc/md/green_kubo.hpp>

#include <fstream>
#include <optional>
#include <string>

namespace mdt {

template <class R>
struct SideOutputs {
  void add(CLI::App&) {}
  void open() {}
  void write(const StatePoint&, const R&) {}
  void close() {}
};

template <>
struct SideOutputs<ktc::GreenKuboResult> {
  std::string running;  ///< --running's file name; empty: none
  std::optional<std::ofstream> out;
  void add(CLI::App& sub);
  /// Opened before the computation, so that a bad path fails at once.
  void open();
  void write(const StatePoint& sp, const ktc::GreenKuboResult& r);
  /// After the table (it is not lost when the side file fails).
  void close();
};

}  // namespace mdt
