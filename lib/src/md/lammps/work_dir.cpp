// The LAMMPS engine's work directory: see md/lammps/work_dir.hpp.
#include "md/lammps/work_dir.hpp"

#include <ktc/core/error.hpp>

#include <cstdlib>
#include <fstream>
#include <system_error>

namespace ktc::detail::lammps {

WorkDir::WorkDir(const std::string& given, const std::string& sub) {
  if (!given.empty()) {
    path_ = fs::path(given) / sub;
    std::error_code ec;
    fs::create_directories(path_, ec);
    if (ec || !fs::is_directory(path_))
      throw Error("lammps: cannot create the work directory " + path_.string() + (ec ? ": " + ec.message() : ""));
    return;
  }
  std::string tmpl = (fs::temp_directory_path() / "ktc-lammps-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw Error("lammps: cannot create a temporary directory " + tmpl);
  path_ = tmpl;
  owned_ = true;
}

WorkDir::~WorkDir() {
  std::error_code ec;
  if (owned_) fs::remove_all(path_, ec);
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  out.close();
  if (!out) throw Error("lammps: cannot write " + p.string());
}

void clear_own_files(const WorkDir& dir) {
  for (const char* name : file::all) {
    std::error_code ec;
    fs::remove(dir / name, ec);
    if (ec) throw Error("lammps: " + (dir / name).string() + ": cannot remove the previous run's file: " + ec.message());
  }
}

}  // namespace ktc::detail::lammps
