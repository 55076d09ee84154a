// The LAMMPS engine under faults: fake `lmp` programs (tests/faults/fake_lmp) that fail, crash,
// hang, leave children, write nothing, or write truncated, cut, short or garbage output
// (ktc/md/lammps/lammps.hpp; docs/md_transport.md, "LAMMPS as an untrusted program"). The well-behaved
// fake plays back a real LAMMPS run of the same deck (fake_lmp/recorded), so the options below
// are the ones it was recorded with. Each fault test fails on an engine that trusts LAMMPS.
#include <catch2/catch.hpp>

#include <ktc/core/interrupt.hpp>
#include <ktc/md/lammps/lammps.hpp>
#include <ktc/core/parallel.hpp>
#include <ktc/potential/potential_spec.hpp>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <sys/types.h>
#include <unistd.h>

using namespace ktc;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string fake_dir = KTC_DATA_DIR "/../tests/faults/fake_lmp/";

std::string fake(const std::string& name) { return fake_dir + name; }

/// A private folder for one test: TMPDIR points into it (ktc's temporary work directories are made
/// there, so a test can see that none is left) and the fakes append their pids to `pids`.
class Sandbox {
 public:
  Sandbox() {
    std::string tmpl = (fs::temp_directory_path() / "ktc-lammps-faults-XXXXXX").string();
    REQUIRE(mkdtemp(tmpl.data()) != nullptr);
    root = tmpl, tmp = root / "tmp";
    fs::create_directory(tmp);
    if (const char* t = std::getenv("TMPDIR")) old_tmpdir_ = t;
    setenv("TMPDIR", tmp.c_str(), 1);
    setenv("KTC_FAKE_PIDS", (root / "pids").c_str(), 1);
  }
  ~Sandbox() {
    if (old_tmpdir_) setenv("TMPDIR", old_tmpdir_->c_str(), 1);
    else unsetenv("TMPDIR");
    unsetenv("KTC_FAKE_PIDS");
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  /// The pids the fakes wrote.
  std::vector<pid_t> pids() const {
    std::ifstream in(root / "pids");
    std::vector<pid_t> out;
    for (long p; in >> p;) out.push_back(static_cast<pid_t>(p));
    return out;
  }
  /// True when no temporary work directory is left.
  bool no_work_dir_left() const { return fs::is_empty(tmp); }

  fs::path root, tmp;

 private:
  std::optional<std::string> old_tmpdir_;
};

/// True once `pid` has ended: no such process, or a zombie that only init has still to reap.
bool ended(pid_t pid) {
  if (::kill(pid, 0) != 0) return errno == ESRCH;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string s;
  std::getline(stat, s);
  const std::size_t close = s.rfind(')');
  return close != std::string::npos && close + 2 < s.size() && s[close + 2] == 'Z';
}

/// `pid` ends within a second (an orphan is reaped by init, not at once).
bool ends_soon(pid_t pid) {
  for (int k = 0; k < 100 && !ended(pid); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return ended(pid);
}

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const Potential& lucy() {
  static const Potential p = parse_potential("lucy:dim=2");
  return p;
}

// The shapes the recordings were made with (fake_lmp/recorded/README).
GreenKuboOptions gk_options() {
  GreenKuboOptions g;
  g.state.particles = 64, g.state.steps = 400, g.state.equilibration = 40;
  g.runs = 1, g.blocks = 4, g.t_max = 0.5, g.t_cut = 0.4, g.threads = 1, g.diffusion = false;
  return g;
}

SllodOptions shear_options() {
  SllodOptions s;
  s.state.particles = 64, s.state.steps = 200, s.state.equilibration = 20;
  s.rate = 0.5, s.blocks = 2;
  return s;
}

HeatFlowOptions heat_options() {
  HeatFlowOptions h;
  h.state.particles = 64, h.state.steps = 600, h.state.equilibration = 100, h.state.elongation = 4;
  h.slabs = 12, h.swap_every = 20, h.blocks = 2;
  return h;
}

LammpsOptions with(const std::string& executable, double timeout = 30) {
  LammpsOptions lo;
  lo.executable = executable, lo.timeout = timeout, lo.table_points = 100;
  return lo;
}

/// The three LAMMPS methods, each run on the options of its recording.
struct Method {
  const char* name;
  const char* output;  ///< the file the damaging fakes damage (fake_lmp/common.sh)
  std::function<void(const LammpsOptions&)> run;
};

const std::vector<Method>& methods() {
  static const std::vector<Method> m = {
      {"green-kubo", "corr.dat", [](const LammpsOptions& lo) { lammps_green_kubo(lucy(), gk_options(), lo); }},
      {"shear", "shear.dat", [](const LammpsOptions& lo) { lammps_shear(lucy(), shear_options(), lo); }},
      {"heat", "profile.dat", [](const LammpsOptions& lo) { lammps_heat_flow(lucy(), heat_options(), lo); }},
  };
  return m;
}

}  // namespace

TEST_CASE("lammps faults: a LAMMPS that works is read back whole (the recorded real runs)", "[lammps][faults]") {
  // The positive control: the strict readers accept LAMMPS' real output of these decks.
  Sandbox box;
  const LammpsOptions lo = with(fake("recorded.sh"));
  const GreenKuboResult g = lammps_green_kubo(lucy(), gk_options(), lo);
  CHECK(g.run.status == Status::ok);
  CHECK(std::isfinite(g.eta.value));
  CHECK(g.eta.error > 0);
  CHECK(g.eta_t.t.size() == 51u);  // t_max 0.5 / dt 0.01 + 1 lags
  const SllodResult s = lammps_shear(lucy(), shear_options(), lo);
  CHECK(s.run.status == Status::ok);
  CHECK(s.eta_error > 0);
  // The productions cover the steps asked (issue 31: shear's 200 ran 128, heat's 480 after the
  // transient 320): whole blocks, at most a sixteenth more; the recordings hold exactly these blocks.
  CHECK(s.run.steps >= 20 + 200);
  CHECK(s.run.steps <= 20 + 200 + 200 / 16);
  const HeatFlowResult h = lammps_heat_flow(lucy(), heat_options(), lo);
  CHECK(h.run.status == Status::ok);
  CHECK(h.slab_T.size() == 12u);
  CHECK(h.run.steps >= 100 + 600);
  CHECK(h.run.steps <= 100 + 600 + 600 / 16);
  CHECK(box.no_work_dir_left());
}

TEST_CASE("lammps faults: a failed or crashed lmp is an error with its status and the end of its log", "[lammps][faults]") {
  Sandbox box;
  for (const Method& m : methods()) {
    INFO(m.name);
    CHECK_THROWS_WITH(m.run(with(fake("fail.sh"))),
                      Contains("failed (exit status 1)") && Contains("ERROR: Unknown pair style table/fake"));
    CHECK_THROWS_WITH(m.run(with(fake("segv.sh"))), Contains("was killed by signal 11"));
    CHECK_THROWS_WITH(m.run(with(fake_dir + "no-such-lmp")), Contains("could not be started"));
  }
  CHECK(box.no_work_dir_left());
}

TEST_CASE("lammps faults: an lmp that exits 0 and writes nothing is an error, not a result", "[lammps][faults]") {
  Sandbox box;
  for (const Method& m : methods()) {
    INFO(m.name);
    CHECK_THROWS_WITH(m.run(with(fake("nothing.sh"))), Contains("not written") && Contains("exited with status 0"));
    CHECK_THROWS_WITH(m.run(with("/bin/true")), Contains("not written"));
  }
}

TEST_CASE("lammps faults: a second run into the same directory never reads the first run's output", "[lammps][faults]") {
  // The first run leaves its outputs in --lammps-dir; a second lmp that writes nothing must fail
  // (it used to return the first run's numbers under the new state point's labels). A user's own
  // file in the directory survives.
  Sandbox box;
  for (const Method& m : methods()) {
    INFO(m.name);
    const fs::path dir = box.root / m.name;
    LammpsOptions lo = with(fake("recorded.sh"));
    lo.workdir = dir.string();
    REQUIRE_NOTHROW(m.run(lo));
    fs::path sub;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.path().filename() == m.output) sub = e.path().parent_path();
    REQUIRE(!sub.empty());
    std::ofstream(sub / "notes.txt") << "mine\n";
    lo.executable = "/bin/true";
    CHECK_THROWS_WITH(m.run(lo), Contains("not written"));
    CHECK(!fs::exists(sub / m.output));
    CHECK(fs::exists(sub / "notes.txt"));
  }
}

namespace {

/// Every damaging fake on one method: an Error naming the damaged file, what is wrong and the line.
void check_damaged_output(const Method& m) {
  Sandbox box;
  struct Fault {
    const char* fake;
    const char* says;
  };
  const Fault faults[] = {
      {"truncated.sh", "the file ends after"},  // a window with fewer rows than its header says, or too few blocks
      {"halfwritten.sh", "(line "},            // the last line cut (or, for shear, the last number)
      {"columns.sh", "columns, expected"},
      {"garbage.sh", "\"1.2abc\" is not a finite number"},
      {"nan.sh", "\"-nan\" is not a finite number"},
  };
  for (const Fault& f : faults) {
    INFO(m.name << " with " << f.fake);
    CHECK_THROWS_WITH(m.run(with(fake(f.fake))), Contains(m.output) && Contains(f.says) && Contains("(line "));
  }
  CHECK(box.no_work_dir_left());
}

}  // namespace

TEST_CASE("lammps faults: truncated, cut, short-row, garbage and non-finite Green-Kubo output is an error naming file and line", "[lammps][faults]") {
  check_damaged_output(methods()[0]);
}

TEST_CASE("lammps faults: truncated, cut, short-row, garbage and non-finite shear output is an error naming file and line", "[lammps][faults]") {
  check_damaged_output(methods()[1]);
}

TEST_CASE("lammps faults: truncated, cut, short-row, garbage and non-finite heat-flow output is an error naming file and line", "[lammps][faults]") {
  check_damaged_output(methods()[2]);
}

TEST_CASE("lammps faults: an lmp that hangs is stopped at the timeout, with nothing left behind", "[lammps][faults]") {
  Sandbox box;
  const double took = seconds_of([&] {
    CHECK_THROWS_WITH(lammps_green_kubo(lucy(), gk_options(), with(fake("hang.sh"), 1)), Contains("did not finish within 1 s"));
  });
  CHECK(took < 3);
  const std::vector<pid_t> pids = box.pids();
  REQUIRE(pids.size() == 1u);
  CHECK(ends_soon(pids[0]));
  CHECK(box.no_work_dir_left());
}

TEST_CASE("lammps faults: children that ignore SIGTERM are killed after the grace period", "[lammps][faults]") {
  Sandbox box;
  LammpsOptions lo = with(fake("stubborn.sh"), 0.3);
  lo.kill_grace = 0.2;
  const double took = seconds_of([&] { CHECK_THROWS_WITH(lammps_shear(lucy(), shear_options(), lo), Contains("did not finish")); });
  CHECK(took < 2);
  const std::vector<pid_t> pids = box.pids();
  REQUIRE(pids.size() == 2u);  // the shell and its child sleep
  for (pid_t p : pids) CHECK(ends_soon(p));
  CHECK(box.no_work_dir_left());
}

TEST_CASE("lammps faults: an interrupt request stops lmp and its children and unwinds as Interrupted", "[lammps][faults]") {
  Sandbox box;
  clear_interrupt();
  std::thread asker([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    request_interrupt(SIGTERM);
  });
  const double took = seconds_of([&] {
    try {
      lammps_heat_flow(lucy(), heat_options(), with(fake("children.sh")));
      FAIL("no exception");
    } catch (const Interrupted& e) {
      CHECK(e.signal() == SIGTERM);
    }
  });
  asker.join();
  clear_interrupt();
  CHECK(took < 2);
  const std::vector<pid_t> pids = box.pids();
  REQUIRE(pids.size() == 2u);  // the shell and its child sleep
  for (pid_t p : pids) CHECK(ends_soon(p));
  CHECK(box.no_work_dir_left());
  // Requested before the start: nothing is started at all.
  request_interrupt();
  CHECK_THROWS_AS(lammps_green_kubo(lucy(), gk_options(), with(fake("hang.sh"))), Interrupted);
  clear_interrupt();
  CHECK(box.pids().size() == 2u);
}

TEST_CASE("lammps faults: when one parallel run fails the others are stopped at once", "[lammps][faults]") {
  Sandbox box;
  GreenKuboOptions g = gk_options();
  g.runs = 2, g.threads = 2;
  const double took = seconds_of([&] {
    CHECK_THROWS_WITH(lammps_green_kubo(lucy(), g, with(fake("first_fails.sh"))), Contains("run 0 fails"));
  });
  CHECK(took < 2);  // not the 30 s timeout of the hanging run
  for (pid_t p : box.pids()) CHECK(ends_soon(p));
  CHECK(box.no_work_dir_left());
}

TEST_CASE("lammps faults: a failed run of a set stops the set's other runs at once and is the error reported", "[lammps][faults]") {
  // A set of shear and heat-flow runs as ktc-md-transport and Python run them (parallel_for with its
  // stop flag as LammpsOptions::cancel): the failing one ends at once, the others hang. They used to
  // run on until their own end (here the 30 s timeout; in use a day) after the failure.
  Sandbox box;
  const double took = seconds_of([&] {
    try {
      parallel_for(4, 4, [&](std::size_t k, const std::atomic<bool>& stop) {
        LammpsOptions lo = with(fake(k == 2 ? "fail.sh" : "hang.sh"));
        lo.cancel = &stop;
        if (k % 2) lammps_heat_flow(lucy(), heat_options(), lo);
        else lammps_shear(lucy(), shear_options(), lo);
      });
      FAIL("no exception");
    } catch (const Error& e) {
      CHECK_THAT(e.what(), Contains("failed (exit status 1)") && Contains("fail.sh"));  // the failure, not a stopped sibling
    }
  });
  CHECK(took < 2);
  for (pid_t p : box.pids()) CHECK(ends_soon(p));
  CHECK(box.no_work_dir_left());
  // A run whose set has already stopped starts nothing.
  const std::size_t started = box.pids().size();
  const std::atomic<bool> stopped{true};
  LammpsOptions lo = with(fake("hang.sh"));
  lo.cancel = &stopped;
  CHECK_THROWS_WITH(lammps_shear(lucy(), shear_options(), lo), Contains("was stopped (another run failed)"));
  CHECK(box.pids().size() == started);
  CHECK(box.no_work_dir_left());
}

TEST_CASE("lammps faults: bad LAMMPS options are refused before anything runs", "[lammps][faults]") {
  Sandbox box;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::vector<LammpsOptions> bad;
  for (double t : {-1.0, nan, inf}) {
    bad.push_back(with(fake("hang.sh"), t));
    bad.push_back(with(fake("hang.sh")));
    bad.back().kill_grace = t;
  }
  bad.push_back(with(""));
  bad.push_back(with(fake("hang.sh")));
  bad.back().ranks = 0;
  for (const Method& m : methods())
    for (const LammpsOptions& lo : bad) {
      INFO(m.name << " timeout " << lo.timeout << " grace " << lo.kill_grace << " ranks " << lo.ranks);
      CHECK_THROWS_AS(m.run(lo), InvalidArgument);
    }
  CHECK_THROWS_WITH(validate("f", with("lmp", -1)), Contains("lo.timeout"));
  CHECK_NOTHROW(validate("f", with("lmp", 0)));  // 0: no limit
  CHECK(box.pids().empty());
  CHECK(box.no_work_dir_left());
}

TEST_CASE("lammps faults: lammps_available looks the program up without running it", "[lammps][faults]") {
  Sandbox box;
  CHECK(lammps_available(with(fake("hang.sh"))));
  CHECK(box.pids().empty());  // not started
  CHECK(!lammps_available(with(fake_dir + "no-such-lmp")));
  CHECK(!lammps_available(with(fake_dir + "common.sh")));  // not executable
  CHECK(!lammps_available(with("ktc-no-such-program-on-path")));
}
