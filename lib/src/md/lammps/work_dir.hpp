#pragma once
// The LAMMPS engine's work directory (md/lammps/lammps.cpp and the three methods beside it): the
// files ktc writes into it or reads back, the directory itself (given and kept, or temporary and
// removed), a file written there, and the removal of an earlier run's files. Private to the library.
#include <filesystem>
#include <string>

namespace ktc::detail::lammps {

namespace fs = std::filesystem;

/// The files ktc writes into a work directory or reads back from it — the only ones it removes.
namespace file {
constexpr const char* deck = "in.ktc";
constexpr const char* data = "start.data";
constexpr const char* table = "pot.table";
constexpr const char* log = "log.lammps";
constexpr const char* screen = "lmp.out";  ///< lmp's stdout and stderr
constexpr const char* corr = "corr.dat";
constexpr const char* thermo = "thermo.dat";
constexpr const char* shear = "shear.dat";
constexpr const char* moved0 = "moved0.dat";
constexpr const char* moved = "moved.dat";
constexpr const char* profile = "profile.dat";
constexpr const char* const all[] = {deck, data, table, log, screen, corr, thermo, shear, moved0, moved, profile};
}  // namespace file

/// A working directory: the given one (kept) or a fresh temporary one (removed).
class WorkDir {
 public:
  /// `given` / `sub` when `given` is not empty (created if need be), else a fresh temporary directory.
  WorkDir(const std::string& given, const std::string& sub);
  ~WorkDir();
  WorkDir(const WorkDir&) = delete;
  WorkDir& operator=(const WorkDir&) = delete;
  fs::path operator/(const std::string& f) const { return path_ / f; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool owned_ = false;
};

void write_file(const fs::path& p, const std::string& text);

/// Removes ktc's own files (file::all) left in the directory by an earlier run, so that nothing
/// read after this run can be that run's; any other file stays.
void clear_own_files(const WorkDir& dir);

}  // namespace ktc::detail::lammps
