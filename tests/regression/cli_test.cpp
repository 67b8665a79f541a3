// cli_test.cpp — the `vbi` command line, driven as a user would: bad inputs give a non-zero
// exit, a message naming file, line and key, and leave no output folder behind; `vbi modes`
// and `vbi run` write the files they promise.
//
// The binary: $VBI_CLI if set, else <build>/vbi where <build> is the first folder above this
// test executable (/proc/self/exe) that holds CMakeCache.txt. The tests do not depend on the
// vbi_cli target in CMake: build everything (`cmake --build build`) before running them, or
// the CLI may be missing or stale.
//
// Inputs are copies of the shipped files in a scratch folder (experiments/, bridges/,
// vehicles/, profiles/ side by side so that the relative paths still resolve), each test
// changing one thing.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include "vbi/compare/measured_data.hpp"
#include "vbi/vehicle/vehicle_file.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kSource = VBI_SOURCE_DIR;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << part << "\"\nnot in:\n" << text;
}

fs::path CliPath() {
  if (const char* env = std::getenv("VBI_CLI"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (fs::path p = exe.parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p / "CMakeCache.txt", ec)) return p / "vbi";
    if (p == p.root_path()) break;
  }
  return {};
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// A scratch tree with copies of the shipped data, removed at the end of the test.
class Sandbox {
 public:
  Sandbox() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::temp_directory_path() / fmt::format("vbi_cli_{}_{}_{}", info->name(), getpid(),
                                                    counter++);
    fs::remove_all(root_);
    for (const char* d : {"experiments", "bridges", "vehicles", "profiles"})
      fs::create_directories(root_ / d);
    fs::copy_file(kSource / "experiments/brushy_creek.toml", root_ / "experiments/brushy_creek.toml");
    fs::copy_file(kSource / "bridges/brushy_creek.toml", root_ / "bridges/brushy_creek.toml");
    fs::copy_file(kSource / "vehicles/brushy_creek_truck.toml",
                  root_ / "vehicles/brushy_creek_truck.toml");
  }
  ~Sandbox() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  const fs::path& root() const { return root_; }
  fs::path experiment() const { return root_ / "experiments/brushy_creek.toml"; }
  fs::path vehicle() const { return root_ / "vehicles/brushy_creek_truck.toml"; }
  fs::path out() const { return root_ / "out"; }

  // Replaces the first `from` in a copied file by `to` (the one defect of a test).
  void Edit(const fs::path& file, const std::string& from, const std::string& to) const {
    std::string text = ReadAll(file);
    const std::size_t pos = text.find(from);
    ASSERT_NE(pos, std::string::npos) << "\"" << from << "\" not in " << file;
    text.replace(pos, from.size(), to);
    std::ofstream(file) << text;
  }
  void Write(const std::string& relative, const std::string& text) const {
    std::ofstream(root_ / relative) << text;
  }
  // 1-based line of the first `needle` in `file` (to check the line in a message).
  int LineOf(const fs::path& file, const std::string& needle) const {
    const std::string text = ReadAll(file);
    const std::size_t pos = text.find(needle);
    EXPECT_NE(pos, std::string::npos) << needle;
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
  }

  // Runs `vbi <args>` in the source folder; captures exit code, stdout, stderr.
  CliResult Run(const std::vector<std::string>& args) const {
    CliResult r;
    const fs::path cli = CliPath();
    if (cli.empty() || !fs::exists(cli)) {
      ADD_FAILURE() << "vbi CLI not found (looked for <build>/vbi above /proc/self/exe; set "
                       "VBI_CLI to override): build the vbi_cli target";
      return r;
    }
    std::string cmd = "cd " + Quote(kSource.string()) + " && " + Quote(cli.string());
    for (const auto& a : args) cmd += " " + Quote(a);
    const fs::path so = root_ / "stdout.txt", se = root_ / "stderr.txt";
    cmd += " > " + Quote(so.string()) + " 2> " + Quote(se.string());
    const int status = std::system(cmd.c_str());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = ReadAll(so);
    r.err = ReadAll(se);
    fs::remove(so);
    fs::remove(se);
    return r;
  }

  // No output folder and no staging folder (".out.partial-…") left in the sandbox.
  ::testing::AssertionResult NoOutputLeft() const {
    if (fs::exists(out())) return ::testing::AssertionFailure() << out() << " exists";
    for (const auto& e : fs::directory_iterator(root_))
      if (e.path().filename().string().starts_with(".out"))
        return ::testing::AssertionFailure() << "staging folder left: " << e.path();
    return ::testing::AssertionSuccess();
  }

 private:
  fs::path root_;
};

// "<file>:<line>: " as the messages print it.
std::string At(const fs::path& file, int line) { return fmt::format("{}:{}: ", file.string(), line); }

// ------------------------------------------------------------------------------ bad input

TEST(Cli, UnknownKeyInAnExperiment) {
  Sandbox s;
  s.Edit(s.experiment(), "approach_length = \"100 ft\"", "approach_length = \"100 ft\"\nlanes = 3");
  const CliResult r = s.Run({"run", s.experiment().string(), "--out", s.out().string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, At(s.experiment(), s.LineOf(s.experiment(), "lanes = 3")) +
                                  "route.lanes: unknown key"));
  EXPECT_TRUE(s.NoOutputLeft());
}

TEST(Cli, MissingFiles) {
  Sandbox s;
  // The experiment itself.
  const fs::path nope = s.root() / "experiments/nope.toml";
  CliResult r = s.Run({"run", nope.string(), "--out", s.out().string()});
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(Contains(r.err, nope.string()));
  EXPECT_TRUE(Contains(r.err, "does not exist"));
  EXPECT_TRUE(s.NoOutputLeft());
  // A file the experiment names.
  s.Edit(s.experiment(), "../vehicles/brushy_creek_truck.toml", "../vehicles/no_truck.toml");
  r = s.Run({"run", s.experiment().string(), "--out", s.out().string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, At(s.experiment(), s.LineOf(s.experiment(), "vehicle = ")) +
                                  "vehicle = \"../vehicles/no_truck.toml\": file not found"));
  EXPECT_TRUE(s.NoOutputLeft());
}

TEST(Cli, NegativeMassInTheVehicle) {
  Sandbox s;
  s.Edit(s.vehicle(), "unsprung_mass = \"900 lbm\"", "unsprung_mass = \"-900 lbm\"");
  const CliResult r = s.Run({"run", s.experiment().string(), "--out", s.out().string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // The file as the experiment names it (relative to the experiment's folder).
  EXPECT_TRUE(Contains(r.err, fmt::format("brushy_creek_truck.toml:{}: axle[0].unsprung_mass = "
                                          "\"-900 lbm\": must be > 0",
                                          s.LineOf(s.vehicle(), "-900 lbm"))));
  EXPECT_TRUE(s.NoOutputLeft());
  // `vbi check` says the same, with the same exit code.
  const CliResult c = s.Run({"check", s.vehicle().string()});
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_TRUE(Contains(c.err, At(s.vehicle(), s.LineOf(s.vehicle(), "-900 lbm")) +
                                  "axle[0].unsprung_mass = \"-900 lbm\": must be > 0"));
}

TEST(Cli, MalformedMeasuredProfileCsv) {
  Sandbox s;
  s.Write("profiles/bad.csv", "# made-up profile with a typo on line 4\nstation_ft,elevation_in\n"
                              "0,0\n1,0.o5\n2,0\n");
  s.Edit(s.experiment(), "[[profile]]\nname = \"smooth\"",
         "[[profile]]\nname = \"measured\"\n[[profile.feature]]\nkind = \"measured\"\n"
         "path = \"left\"\nfile = \"../profiles/bad.csv\"\n\n[[profile]]\nname = \"smooth\"");
  const CliResult r = s.Run({"run", s.experiment().string(), "--out", s.out().string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, At(s.experiment(), s.LineOf(s.experiment(), "../profiles/bad.csv")) +
                                  "profile[0].feature[0].file = \"../profiles/bad.csv\": "
                                  "malformed profile file"));
  EXPECT_TRUE(Contains(r.err, "bad.csv:4: elevation \"0.o5\" is not a number"));
  EXPECT_TRUE(s.NoOutputLeft());
}

// A corrupt IH-35 data file: `vbi check` finds it (it used to pass), and `vbi run` refuses it
// before the runs, not after all of them.
TEST(Cli, CheckAndRunReadTheComparisonDataFirst) {
  Sandbox s;
  fs::create_directories(s.root() / "i35");
  for (const auto& e : fs::directory_iterator(kSource / "experiments/data/i35"))
    if (e.path().extension() == ".csv") fs::copy_file(e.path(), s.root() / "i35" / e.path().filename());
  const fs::path obs = s.root() / "i35/observations.csv";
  s.Edit(obs, "\nC.1,1,1,10,I,1,1,30,34,", "\nC.1,1,1,10,I,1,1,30,3x,");
  const std::string exp = (kSource / "experiments/i35_pavement.toml").string();
  const std::string data = "experiment.comparison.data=" + (s.root() / "i35").string();
  CliResult r = s.Run({"check", exp, "--set", data});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, obs.string() + ":2: L_2L = \"3x\": must be a number")) << r.err;
  r = s.Run({"run", exp, "--set", data, "--out", s.out().string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, obs.string() + ":2: L_2L = \"3x\""));
  EXPECT_EQ(r.err.find("[  1/"), std::string::npos) << "a run was simulated:\n" << r.err;
  EXPECT_TRUE(s.NoOutputLeft());
  // The shipped data passes.
  r = s.Run({"check", exp});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(Cli, NaNQuantity) {
  Sandbox s;
  s.Edit(s.experiment(), "approach_length = \"100 ft\"", "approach_length = \"nan ft\"");
  const CliResult r = s.Run({"run", s.experiment().string(), "--out", s.out().string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, At(s.experiment(), s.LineOf(s.experiment(), "nan ft")) +
                                  "route.approach_length = \"nan ft\": value is not finite; "
                                  "expected a length"));
  EXPECT_TRUE(s.NoOutputLeft());
}

TEST(Cli, UnstableTimeStepIsRefusedWithTheLimit) {
  Sandbox s;
  // steps_per_period = 0: past the resolution check (study_checks_test), to Newmark's own
  // stability limit.
  s.Edit(s.experiment(), "newmark = \"average\"", "newmark = \"linear\"\nbridge_form = \"fe\"\nsteps_per_period = 0");
  s.Edit(s.experiment(), "time_step = \"0.5 ms\"", "time_step = \"5 ms\"");
  const CliResult r = s.Run({"run", s.experiment().string(), "--out", s.out().string(), "--run",
                             "N_30mph_coupled", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "time step 5 ms is unstable for Newmark beta = 0.1667"));
  EXPECT_TRUE(Contains(r.err, "so the step must be <= "));
  EXPECT_TRUE(Contains(r.err, " ms; use a smaller step"));
  EXPECT_TRUE(s.NoOutputLeft());
}

TEST(Cli, ExistingOutputIsRefusedWithoutForce) {
  Sandbox s;
  fs::create_directories(s.out());
  std::ofstream(s.out() / "keep.txt") << "earlier result\n";
  const CliResult r = s.Run({"modes", (s.root() / "bridges/brushy_creek.toml").string(), "--out",
                             s.out().string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, s.out().string() + ": output exists; use --force to overwrite it"));
  EXPECT_EQ(ReadAll(s.out() / "keep.txt"), "earlier result\n");
  EXPECT_FALSE(fs::exists(s.out() / "modes.csv"));
  const CliResult run = s.Run({"run", s.experiment().string(), "--out", s.out().string(), "--run",
                               "N_30mph_coupled"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_TRUE(Contains(run.err, "output exists; use --force"));
  EXPECT_FALSE(fs::exists(s.out() / "summary.csv"));
}

// ---------------------------------------------------------------- output folders (no data loss)

TEST(CliOutput, TrailingSlashAndDotDoNotLoseTheOutput) {
  Sandbox s;
  const std::string bridge = (s.root() / "bridges/brushy_creek.toml").string();
  ASSERT_EQ(s.Run({"modes", bridge, "--out", s.out().string()}).exit_code, 0);
  // `--out DIR/ --force` used to stage inside DIR, delete it and exit 4 writing nothing.
  CliResult r = s.Run({"modes", bridge, "--out", s.out().string() + "/", "--force"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(s.out() / "modes.csv"));
  // `--out . --force` used to empty the current folder (here: the output itself).
  const fs::path keep = s.root() / "mine";
  fs::create_directories(keep);
  std::ofstream(keep / "notes.txt") << "mine\n";
  r = s.Run({"modes", bridge, "--out", keep.string(), "--force"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "not a vbi output folder (no .vbi-output file); not replaced even with --force"));
  EXPECT_EQ(ReadAll(keep / "notes.txt"), "mine\n");
  r = s.Run({"modes", bridge, "--out", kSource.string() + "/.", "--force"});  // the working folder
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "contains the current folder"));
  EXPECT_TRUE(fs::exists(kSource / "CMakeLists.txt"));
}

TEST(CliOutput, UnwritablePlacesAndAnEmptyOutAreInputErrors) {
  Sandbox s;
  std::ofstream(s.root() / "a_file") << "x\n";
  const std::string bridge = (s.root() / "bridges/brushy_creek.toml").string();
  for (const std::string out : {std::string("/dev/null/x"), std::string("/proc/vbi_x"),
                                (s.root() / "a_file/x").string()}) {
    SCOPED_TRACE(out);
    const CliResult r = s.Run({"modes", bridge, "--out", out});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "error: " + out + ": cannot "));
  }
  for (const std::string cmd : {"modes", "run"}) {
    const CliResult r = s.Run({cmd, cmd == "modes" ? bridge : s.experiment().string(), "--out", ""});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "--out \"\": an empty output folder"));
  }
}

TEST(CliOutput, TwoRunsToOneNewFolderCannotBothSucceed) {
  Sandbox s;
  // The first holds the lock while it computes (the whole study, one thread: seconds).
  const std::string first = "cd " + Quote(kSource.string()) + " && " + Quote(CliPath().string()) +
                            " run " + Quote(s.experiment().string()) + " --out " + Quote(s.out().string()) +
                            " --quiet --threads 1 > /dev/null 2>&1 & echo $!";
  FILE* p = ::popen(first.c_str(), "r");
  ASSERT_NE(p, nullptr);
  int pid = 0;
  ASSERT_EQ(std::fscanf(p, "%d", &pid), 1);
  ::pclose(p);
  const fs::path lock = s.root() / ".out.lock";
  // Generous waits: a loaded CI machine may take seconds to load the study and minutes to run it.
  for (int i = 0; i < 3000 && !fs::exists(lock); ++i) ::usleep(20000);
  ASSERT_TRUE(fs::exists(lock)) << "the first run did not take the lock within 60 s";
  const CliResult r = s.Run({"run", s.experiment().string(), "--out", s.out().string(), "--quiet",
                             "--run", "N_30mph_coupled"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, fmt::format("another vbi process (PID {}) is writing this output folder", pid)));
  for (int i = 0; i < 30000 && ::kill(pid, 0) == 0; ++i) ::usleep(20000);  // the first finishes
  EXPECT_TRUE(fs::exists(s.out() / "report.md"));
  EXPECT_FALSE(fs::exists(lock));
}

TEST(CliOutput, ModesAnswersEveryTime) {
  Sandbox s;
  const fs::path bridge = s.root() / "bridges/brushy_creek.toml";
  // The default folder out/modes_<bridge>, relative to the working folder (the source tree):
  // a bridge named after this test's sandbox so as not to touch a user's out/.
  const fs::path mine = s.root() / "bridges" / fmt::format("cli_modes_twice_{}.toml", ::getpid());
  fs::copy_file(bridge, mine);
  for (int k = 0; k < 2; ++k) {
    const CliResult r = s.Run({"modes", mine.string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, "f [Hz]"));
  }
  fs::remove_all(kSource / "out" / ("modes_" + mine.stem().string()));
}

// ------------------------------------------------------------- command line (exit 2, one line)

TEST(Cli, CommandLineMistakesExitTwoInTheProjectsStyle) {
  Sandbox s;
  CliResult r = s.Run({"run", s.root().string() + "/experiments"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "error: " + s.root().string() + "/experiments: is a folder, not a file"));
  r = s.Run({"run", s.root().string() + "/experiments/nope.toml"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "nope.toml: file does not exist"));
  r = s.Run({"run", s.experiment().string(), "--threads", "-1"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "error: --threads: \"-1\": must be a whole number from 0 to 4096 (worker "
                              "threads; 0 = all cores)\n"));
  r = s.Run({"run", s.experiment().string(), "--threads", "many"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "error: "));
  r = s.Run({"run", s.experiment().string(), "--no-such-option"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(s.NoOutputLeft());
}

TEST(Cli, UnknownRunListsTheRunsAndGlobsSelect) {
  Sandbox s;
  CliResult r = s.Run({"run", s.experiment().string(), "--out", s.out().string(), "--run", "N_31mph_coupled"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "--run N_31mph_coupled: no such run; the runs are: smooth_30mph_coupled, K_10mph_coupled, "));
  EXPECT_TRUE(s.NoOutputLeft());
  r = s.Run({"run", s.experiment().string(), "--out", s.out().string(), "--run", "N_30mph_*", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* n : {"N_30mph_coupled", "N_30mph_one-way", "N_30mph_forces-only"})
    EXPECT_TRUE(fs::exists(s.out() / "runs" / (std::string(n) + ".csv"))) << n;
}

// ------------------------------------------------------- failures after the output is staged
// A run that fails while solving, after `vbi run` has created its staging folder. The honest
// trigger found: a board height that passes validation (finite, with a unit) but overflows
// the tyre force — "1e306 in" on pattern L: k_t·h = 7e5 N/m × 2.5e304 m = inf, so the state
// turns NaN and RunNewmark's finiteness check throws SolverError (exit 3) mid-crossing, while
// the other run asked (N) succeeds. (An unstable Newmark step is the other post-staging
// failure: an InputError from RunNewmark, exit 2.) The contact-set-does-not-settle error has
// no honest trigger from a data file (the active set settles in a few iterations for every
// shipped and test case), so it is not tested here.

void MakeLOverflow(const Sandbox& s) {
  s.Edit(s.experiment(),
         "name = \"L\"\ndescription = \"one 3/4-in board on span 1, 10 ft past the abutment\"\n"
         "[[profile.feature]]\nkind = \"board\"\npath = \"both\"\nposition = \"110 ft\"\n"
         "length = \"24 in\"\nheight = \"0.75 in\"",
         "name = \"L\"\ndescription = \"one 3/4-in board on span 1, 10 ft past the abutment\"\n"
         "[[profile.feature]]\nkind = \"board\"\npath = \"both\"\nposition = \"110 ft\"\n"
         "length = \"24 in\"\nheight = \"1e306 in\"");
}

std::vector<std::string> TwoRuns(const Sandbox& s, bool force) {
  std::vector<std::string> a = {"run", s.experiment().string(), "--out", s.out().string(),
                                "--run", "N_30mph_coupled", "--run", "L_30mph_coupled", "--quiet"};
  if (force) a.push_back("--force");
  return a;
}

TEST(Cli, RunThatDivergesAfterStagingLeavesNoOutput) {
  Sandbox s;
  MakeLOverflow(s);
  const CliResult r = s.Run(TwoRuns(s, false));
  EXPECT_EQ(r.exit_code, 3) << r.err;  // SolverError
  EXPECT_TRUE(Contains(r.err, "solver error: "));
  EXPECT_TRUE(Contains(r.err, "the state is not finite (diverged)"));
  EXPECT_TRUE(s.NoOutputLeft());  // neither the target nor the staging folder
}

TEST(Cli, ForcedRunThatFailsKeepsThePreviousOutput) {
  Sandbox s;
  fs::create_directories(s.out() / "runs");
  std::ofstream(s.out() / ".vbi-output") << "an earlier vbi output\n";  // replaceable with --force
  std::ofstream(s.out() / "keep.txt") << "earlier result\n";
  std::ofstream(s.out() / "runs" / "old.csv") << "t_s\n0\n";
  auto previous_intact = [&]() {
    EXPECT_EQ(ReadAll(s.out() / "keep.txt"), "earlier result\n");
    EXPECT_EQ(ReadAll(s.out() / "runs" / "old.csv"), "t_s\n0\n");
    EXPECT_FALSE(fs::exists(s.out() / "summary.csv"));
    EXPECT_FALSE(fs::exists(s.out() / "report.md"));
    for (const auto& e : fs::directory_iterator(s.root()))
      EXPECT_FALSE(e.path().filename().string().starts_with(".out")) << "staging left: " << e.path();
  };
  // A solver failure (exit 3) ...
  MakeLOverflow(s);
  const CliResult r = s.Run(TwoRuns(s, true));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(Contains(r.err, "the state is not finite (diverged)"));
  previous_intact();
  // ... and a step the run refuses (exit 2), both with --force.
  // steps_per_period = 0: past the resolution check (study_checks_test), to Newmark's own
  // stability limit.
  s.Edit(s.experiment(), "newmark = \"average\"", "newmark = \"linear\"\nbridge_form = \"fe\"\nsteps_per_period = 0");
  s.Edit(s.experiment(), "time_step = \"0.5 ms\"", "time_step = \"5 ms\"");
  const CliResult u = s.Run({"run", s.experiment().string(), "--out", s.out().string(), "--run",
                             "N_30mph_coupled", "--quiet", "--force"});
  EXPECT_EQ(u.exit_code, 2) << u.err;
  EXPECT_TRUE(Contains(u.err, "run N_30mph_coupled: solver.time_step = 5 ms"));
  previous_intact();
}

// A SolverError from the integrator names the experiment file and the run (RunOne wraps it):
// with many runs side by side the user must be able to tell which crossing diverged.
TEST(Cli, SolverErrorNamesTheRunAndTheExperiment) {
  Sandbox s;
  MakeLOverflow(s);
  const CliResult r = s.Run(TwoRuns(s, false));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(Contains(r.err, "L_30mph_coupled"));
  EXPECT_TRUE(Contains(r.err, s.experiment().string()));
}

// ---------------------------------------------------------------------------- good input

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

// vbi influence on the shipped 30 + 30 m girder: the pier moment's line by hand (three-moment
// equation, two equal spans: M_B = −P a (L² − a²)/(4 L²), extreme −L/(6√3) = −2.887 m at
// a = L/√3 = 17.32 m); the CSV in the bridge file's units (SI), the reaction lines sum to 1.
TEST(Cli, InfluenceWritesLinesThatCheckByHand) {
  Sandbox s;
  const CliResult r = s.Run({"influence", (kSource / "bridges/two_span_30m.toml").string(), "--out",
                             s.out().string(), "--per-element", "16"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "moment     P1"));
  std::ifstream in(s.out() / "influence.csv");
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  std::vector<std::string> cols;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  auto col = [&](const std::string& name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    EXPECT_NE(it, cols.end()) << name << " not in " << header;
    return static_cast<std::size_t>(it - cols.begin());
  };
  const std::size_t x = col("station_m"), mp = col("P1_moment_kNm_per_kN"), d1 = col("M1_defl_mm_per_kN");
  const std::size_t ra = col("A1_reaction"), rp = col("P1_reaction"), rb = col("A2_reaction");
  double least = 0, worst = 0, sum_err = 0;
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) v.push_back(std::stod(c));
    const double L = 30, a = v[x] <= L ? v[x] : 2 * L - v[x];
    worst = std::max(worst, std::abs(v[mp] + a * (L * L - a * a) / (4 * L * L)));
    least = std::min(least, v[mp]);
    sum_err = std::max(sum_err, std::abs(v[ra] + v[rp] + v[rb] - 1.0));
    if (v[x] <= 30) EXPECT_GE(v[d1], -1e-9);  // a force anywhere on span 1 deflects its midspan down,
    else EXPECT_LE(v[d1], 1e-9);              // on span 2 it lifts it
  }
  EXPECT_EQ(rows, 24 * 16 + 1);
  EXPECT_LT(worst, 1e-6);  // CSV precision (8 significant digits)
  EXPECT_NEAR(least, -30 / (6 * std::sqrt(3.0)), 2e-3);
  EXPECT_LT(sum_err, 1e-6);
  EXPECT_TRUE(fs::exists(s.out() / "influence.gp"));
}

TEST(Cli, ModesPrintsTheFirstFrequencyAndWritesCsvs) {
  // bridges/brushy_creek.toml: EI chosen so that f1 = 10 Hz (the report's "about 10 Hz");
  // the 30-element FE girder is within 0.1 % of it. Band: ±0.05 Hz.
  constexpr double kF1 = 10.0, kF1Tol = 0.05;
  Sandbox s;
  const CliResult r = s.Run({"modes", "bridges/brushy_creek.toml", "--out", s.out().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The first row under the "f [Hz]" header; its first column is f1.
  std::stringstream ss(r.out);
  std::string line;
  while (std::getline(ss, line) && line.find("f [Hz]") == std::string::npos) {
  }
  ASSERT_TRUE(std::getline(ss, line)) << r.out;
  const double f1 = std::stod(line);
  EXPECT_NEAR(f1, kF1, kF1Tol) << line;
  // modes.csv agrees with the printed value (printed to 4 decimals).
  ASSERT_TRUE(fs::exists(s.out() / "modes.csv"));
  ASSERT_TRUE(fs::exists(s.out() / "mode_shapes.csv"));
  std::stringstream csv(ReadAll(s.out() / "modes.csv"));
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("mode,frequency_hz", 0), 0u) << line;
  std::getline(csv, line);
  const std::vector<std::string> row = SplitCsvLine(line);
  ASSERT_GE(row.size(), 2u);
  EXPECT_EQ(row[0], "1");
  EXPECT_NEAR(std::stod(row[1]), f1, 5e-5);
  EXPECT_EQ(ReadAll(s.out() / "mode_shapes.csv").rfind("station_ft,", 0), 0u);
}

TEST(Cli, RunWritesSummaryRunsAndReport) {
  Sandbox s;
  const std::vector<std::string> runs = {"N_30mph_coupled", "N_30mph_one-way", "K_60mph_coupled",
                                         "L_30mph_coupled"};
  std::vector<std::string> args = {"run", "experiments/brushy_creek.toml", "--out",
                                   s.out().string(), "--quiet"};
  for (const auto& n : runs) {
    args.push_back("--run");
    args.push_back(n);
  }
  const CliResult r = s.Run(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "findings inside their range"));

  // summary.csv: the promised columns, one row per run in the order asked.
  std::stringstream ss(ReadAll(s.out() / "summary.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(ss, line));
  const std::vector<std::string> header = SplitCsvLine(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << "no column " << name << " in " << line;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_run = column("run"), c_profile = column("profile");
  const std::size_t c_speed = column("speed_mph"), c_coupling = column("coupling");
  const std::size_t c_force = column("peak_wheel_force_ratio");
  const std::size_t c_defl = column("peak_deflection_in");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(ss, line))
    if (!line.empty()) rows.push_back(SplitCsvLine(line));
  ASSERT_EQ(rows.size(), runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    SCOPED_TRACE(runs[i]);
    ASSERT_EQ(rows[i].size(), header.size());
    EXPECT_EQ(rows[i][c_run], runs[i]);
    EXPECT_EQ(rows[i][c_profile], runs[i].substr(0, 1));
    EXPECT_EQ(rows[i][c_speed], runs[i].substr(2, 2));
    EXPECT_EQ(rows[i][c_coupling], runs[i].ends_with("one-way") ? "one-way" : "coupled");
    EXPECT_GT(std::stod(rows[i][c_force]), 1.0);  // a board always raises the peak force
    EXPECT_GT(std::stod(rows[i][c_defl]), 0.0);
    // The time series of the run: a header naming units and rows.
    const fs::path ts = s.out() / "runs" / (runs[i] + ".csv");
    ASSERT_TRUE(fs::exists(ts));
    EXPECT_EQ(ReadAll(ts).rfind("t_s,front_station_ft,", 0), 0u);
  }
  const std::string report = ReadAll(s.out() / "report.md");
  EXPECT_TRUE(Contains(report, "# brushy_creek — vbi report"));
  for (const auto& n : runs) EXPECT_TRUE(Contains(report, "| " + n + " |"));
  EXPECT_TRUE(fs::exists(s.out() / "findings.csv"));
  // What was run (model/): the input files as written, the overlay, the effective model.
  EXPECT_EQ(ReadAll(s.out() / "model/vehicles/brushy_creek_truck.toml"),
            ReadAll(kSource / "vehicles/brushy_creek_truck.toml"));
  EXPECT_EQ(ReadAll(s.out() / "model/brushy_creek.toml"), ReadAll(kSource / "experiments/brushy_creek.toml"));
  EXPECT_TRUE(fs::exists(s.out() / "model/bridge/brushy_creek.toml"));
  EXPECT_TRUE(Contains(ReadAll(s.out() / "model/overlay.toml"), "kind = \"overlay\"\n"));
  EXPECT_TRUE(fs::exists(s.out() / "model/effective/brushy_creek.toml"));
}

// ------------------------------------------------------------------------------ overlays

// The value of `column` in the row of `run` of a summary.csv.
std::string SummaryValue(const fs::path& summary, const std::string& run, const std::string& column) {
  std::stringstream ss(ReadAll(summary));
  std::string line;
  std::getline(ss, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  const auto c = static_cast<std::size_t>(std::find(header.begin(), header.end(), column) - header.begin());
  while (std::getline(ss, line)) {
    const std::vector<std::string> row = SplitCsvLine(line);
    if (!row.empty() && row[0] == run && c < row.size()) return row[c];
  }
  ADD_FAILURE() << "no run " << run << " or column " << column << " in " << summary;
  return "nan";
}

std::vector<std::string> RunArgs(const Sandbox& s, const fs::path& out, std::vector<std::string> more) {
  std::vector<std::string> args = {"run", s.experiment().string(), "--out", out.string(), "--quiet",
                                   "--threads", "1"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST(CliOverlay, SetChangesTheResultAndTheSameValueChangesNothing) {
  // Bridge damping 2 % → 3 % at N, 30 mph: the peak girder deflection falls (0.0959 → 0.0921
  // in, 4 %); required: more than 1 %, a change well above any round-off.
  constexpr double kMinDrop = 0.01;
  Sandbox s;
  const fs::path base = s.root() / "base", same = s.root() / "same", damped = s.root() / "damped";
  ASSERT_EQ(s.Run(RunArgs(s, base, {"--run", "N_30mph_coupled"})).exit_code, 0);
  CliResult r = s.Run(RunArgs(s, same, {"--run", "N_30mph_coupled", "--set", "bridge.damping.ratio=2 %"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadAll(same / "summary.csv"), ReadAll(base / "summary.csv"));  // the file's own value
  r = s.Run(RunArgs(s, damped, {"--run", "N_30mph_coupled", "--set", "bridge.damping.ratio = 3 %"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double d0 = std::stod(SummaryValue(base / "summary.csv", "N_30mph_coupled", "peak_deflection_in"));
  const double d1 = std::stod(SummaryValue(damped / "summary.csv", "N_30mph_coupled", "peak_deflection_in"));
  EXPECT_LT(d1, d0 * (1 - kMinDrop)) << d0 << " -> " << d1;
  // The user's file is untouched; the record holds the change.
  EXPECT_TRUE(Contains(ReadAll(s.root() / "bridges/brushy_creek.toml"), "ratio = \"2 %\""));
  EXPECT_TRUE(Contains(ReadAll(damped / "model/overlay.toml"), "\"bridge.damping.ratio\" = \"3 %\"  # --set\n"));
  EXPECT_TRUE(Contains(ReadAll(damped / "model/effective/bridge/brushy_creek.toml"), "ratio = \"3 %\""));
}

TEST(CliOverlay, SetChangesARunAndAppendsOne) {
  Sandbox s;
  // run[0] (smooth, 30 mph) at 20 mph; a new [[run]] (N at 35 mph) appended as run[1].
  const CliResult r = s.Run(RunArgs(s, s.out(), {"--set", "experiment.run[0].speed=20 mph",
                                                 "--set", "experiment.run[1].profile=N",
                                                 "--set", "experiment.run[1].speed=35 mph",
                                                 "--run", "smooth_20mph_coupled", "--run", "N_35mph_coupled"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(SummaryValue(s.out() / "summary.csv", "smooth_20mph_coupled", "speed_mph"), "20");
  EXPECT_EQ(SummaryValue(s.out() / "summary.csv", "N_35mph_coupled", "speed_mph"), "35");
  EXPECT_GT(std::stod(SummaryValue(s.out() / "summary.csv", "N_35mph_coupled", "peak_wheel_force_ratio")), 1.0);
}

TEST(CliOverlay, BadSetsExitTwoNameTheOriginAndLeaveNoOutput) {
  Sandbox s;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"vehicle.axle[1].suspension_stiffness=-5 lbf/in",
       "--set vehicle.axle[1].suspension_stiffness = \"-5 lbf/in\": must be > 0 (applied to "},
      {"bridge.damping.ratioo=3 %", "--set bridge.damping.ratioo = \"3 %\": unknown key (applied to "},
      {"experiment.run[0].speed=30",
       "--set experiment.run[0].speed = 30: must be a string with a unit: a speed"},
      {"experiment.run[0].speed=30 parsecs", "--set experiment.run[0].speed = \"30 parsecs\": "},
      {"experiment.profile[9].name=x",
       "--set experiment.profile[9].name = \"x\": index 9 is beyond the end of profile (5 entries; "
       "profile[5] appends one)"},
      {"experiment.name[0]=x", "--set experiment.name[0] = \"x\": name is a string, not an array"},
      {"experiment.route.approach_length.x=1",
       "--set experiment.route.approach_length.x = 1: route.approach_length is a string, not a table"},
      {"vehicle:class_V.axle[0].tyre_stiffness=1 lbf/in",
       "loads no vehicle file \"class_V.toml\" (it loads: vehicle:brushy_creek_truck)"},
      {"road.x=1", "--set road.x: target \"road\""},
      {"bridge.damping.ratio", "--set bridge.damping.ratio: expected KEY=VALUE"},
  };
  for (const auto& [set, message] : cases) {
    SCOPED_TRACE(set);
    const CliResult r = s.Run(RunArgs(s, s.out(), {"--run", "N_30mph_coupled", "--set", set}));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, message));
    EXPECT_FALSE(Contains(r.err, s.experiment().string() + ":"));  // no line of the file blamed
    EXPECT_TRUE(s.NoOutputLeft());
  }
  // `vbi check` says the same.
  const CliResult c = s.Run({"check", s.experiment().string(), "--set", cases[0].first});
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_TRUE(Contains(c.err, cases[0].second));
}

TEST(CliOverlay, OverlayFilesRunCheckAndYieldToLaterOnes) {
  Sandbox s;
  fs::create_directories(s.root() / "overlays");
  s.Write("overlays/damped.toml", R"(schema = 1
kind = "overlay"
description = "bridge damping 3 %, a stiffer rear tyre"
experiment = "../experiments/brushy_creek.toml"

[set]
"bridge.damping.ratio" = "3 %"
"vehicle.axle[1].tyre_stiffness" = "4500 lbf/in"
)");
  s.Write("overlays/bad.toml", R"(kind = "overlay"
experiment = "../experiments/brushy_creek.toml"
[set]
"bridge.damping.ratio" = "3 %"
"vehicle.axle[1].tyre_stiffness" = "-4500 lbf/in"
)");
  const fs::path damped = s.root() / "overlays/damped.toml", bad = s.root() / "overlays/bad.toml";
  const fs::path a = s.root() / "a", b = s.root() / "b", c = s.root() / "c";
  // vbi run OVERLAY.toml = vbi run EXPERIMENT --overlay OVERLAY.toml = the same --set entries.
  CliResult r = s.Run({"run", damped.string(), "--out", a.string(), "--quiet", "--run", "N_30mph_coupled"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = s.Run(RunArgs(s, b, {"--run", "N_30mph_coupled", "--overlay", damped.string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = s.Run(RunArgs(s, c, {"--run", "N_30mph_coupled", "--set", "bridge.damping.ratio=3 %", "--set",
                           "vehicle.axle[1].tyre_stiffness=4500 lbf/in"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadAll(a / "summary.csv"), ReadAll(b / "summary.csv"));
  EXPECT_EQ(ReadAll(a / "summary.csv"), ReadAll(c / "summary.csv"));
  // --set wins over the overlay file: back to the file's 2 % gives the plain run's deflection.
  const fs::path d = s.root() / "d", plain = s.root() / "plain";
  r = s.Run({"run", damped.string(), "--out", d.string(), "--quiet", "--run", "N_30mph_coupled",
             "--set", "bridge.damping.ratio=2 %", "--set", "vehicle.axle[1].tyre_stiffness=4000 lbf/in"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(s.Run(RunArgs(s, plain, {"--run", "N_30mph_coupled"})).exit_code, 0);
  EXPECT_EQ(ReadAll(d / "summary.csv"), ReadAll(plain / "summary.csv"));
  // check: the good file against its experiment; the bad one with its file and line.
  r = s.Run({"check", damped.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "ok (overlay, applied to "));
  r = s.Run({"check", bad.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, bad.string() + ":5: vehicle.axle[1].tyre_stiffness = \"-4500 lbf/in\": "
                                             "must be > 0"));
  r = s.Run({"run", bad.string(), "--out", s.out().string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(s.NoOutputLeft());
}

TEST(CliOverlay, TheEffectiveModelReproducesTheRunBitForBit) {
  Sandbox s;
  const fs::path first = s.root() / "first", again = s.root() / "again";
  const std::vector<std::string> runs = {"--run", "N_30mph_coupled", "--run", "K_60mph_coupled"};
  std::vector<std::string> args = {"--set", "bridge.damping.ratio=3 %", "--set",
                                   "vehicle.axle[0].tyre_stiffness=4200 lbf/in", "--dt", "0.25 ms"};
  args.insert(args.end(), runs.begin(), runs.end());
  CliResult r = s.Run(RunArgs(s, first, args));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Every solver override is recorded with the overlay.
  const std::string overlay = ReadAll(first / "model/overlay.toml");
  EXPECT_TRUE(Contains(overlay, "\"experiment.solver.time_step\" = \"0.00025 s\"  # --dt\n"));
  EXPECT_TRUE(Contains(overlay, "\"vehicle.axle[0].tyre_stiffness\" = \"4200 lbf/in\"  # --set\n"));
  // No written file of the record holds an absolute path.
  for (const auto& e : fs::recursive_directory_iterator(first / "model/effective")) {
    if (!e.is_regular_file()) continue;
    EXPECT_FALSE(Contains(ReadAll(e.path()), s.root().string())) << e.path();
  }
  EXPECT_FALSE(Contains(overlay, s.root().string()));
  // Rerun the effective experiment alone: summary.csv identical to the byte.
  std::vector<std::string> rerun = {"run", (first / "model/effective/brushy_creek.toml").string(),
                                    "--out", again.string(), "--quiet"};
  rerun.insert(rerun.end(), runs.begin(), runs.end());
  r = s.Run(rerun);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadAll(again / "summary.csv"), ReadAll(first / "summary.csv"));
  EXPECT_EQ(ReadAll(again / "findings.csv"), ReadAll(first / "findings.csv"));
  // The rerun's own record: the same effective files, an empty overlay.
  EXPECT_EQ(ReadAll(again / "model/effective/bridge/brushy_creek.toml"),
            ReadAll(first / "model/effective/bridge/brushy_creek.toml"));
  EXPECT_TRUE(ReadAll(again / "model/overlay.toml").ends_with("[set]\n"));
}


// ------------------------------------------------- the query and diagnosis commands, end to end
TEST(CliCommands, ProfileWritesItsFilesAndPrintsTheIriEveryTime) {
  Sandbox s;
  const fs::path out = s.root() / "profile_out";
  for (int k = 0; k < 2; ++k) {  // a query: it answers every time (an --out folder with --force)
    std::vector<std::string> args = {"profile", (kSource / "experiments/i35_pavement.toml").string(),
                                     "--profile", "R1", "--out", out.string()};
    if (k > 0) args.push_back("--force");
    const CliResult r = s.Run(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(Contains(r.out, "IRI"));
    for (const char* f : {"profile.csv", "psd.csv"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  }
}

TEST(CliCommands, DiagnoseNamesTheHiddenFrictionAndItsOverlayRunsUnchanged) {
  Sandbox s;
  const fs::path out = s.root() / "diag";
  const CliResult d = s.Run({"diagnose", (kSource / "experiments/brushy_creek_diagnosis.toml").string(),
                             "--run", "N_30mph", "--measured",
                             (kSource / "experiments/data/diagnosis/N_30mph.csv").string(),
                             // two rivals keep the CLI test short (the full set: unit/diagnose)
                             "--candidates", "suspension_friction", "--candidates",
                             "speed_tyre_stiffness", "--out", out.string()});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_TRUE(Contains(d.out + d.err, "suspension_friction"));
  for (const char* f : {"report.md", "diagnosis.json", "overlay.toml"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  // The updated model: `vbi run` accepts the overlay unchanged.
  const CliResult r = s.Run({"run", (out / "overlay.toml").string(), "--run", "N_30mph", "--out",
                             (s.root() / "rerun").string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(s.root() / "rerun" / "summary.csv"));
  // A malformed measured file: exit 2, located, no output.
  s.Write("bad.csv", "t_s,G1[mm]\n0.0,0.1\n0.1,\n");
  const CliResult b = s.Run({"diagnose", (kSource / "experiments/brushy_creek_diagnosis.toml").string(),
                             "--run", "N_30mph", "--measured", (s.root() / "bad.csv").string(),
                             "--out", (s.root() / "diag_bad").string()});
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_TRUE(Contains(b.err, "bad.csv:3"));
  EXPECT_FALSE(fs::exists(s.root() / "diag_bad"));
}

// ------------------------------------------------------------------------------ output units

// The header and the first data row of a CSV file.
std::pair<std::vector<std::string>, std::vector<std::string>> HeaderAndRow(const fs::path& csv, int row) {
  std::stringstream ss(ReadAll(csv));
  std::string line;
  std::getline(ss, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  for (int k = 0; k <= row && std::getline(ss, line);) ++k;
  return {header, SplitCsvLine(line)};
}

bool Has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// An SI experiment (speeds typed in km/h and m/s) writes SI columns and names its runs by the
// speeds as typed; `--units us` flips the same runs to US columns, values equal after conversion.
TEST(CliUnits, AnSiExperimentWritesSiAndUnitsUsFlipsIt) {
  Sandbox s;
  const fs::path si = s.root() / "si", us = s.root() / "us";
  const std::string experiment = (kSource / "experiments/two_span_si.toml").string();
  // (three bump heights at one speed: the approach-bump table is written)
  const std::vector<std::string> runs = {"--run", "smooth_60kmh_coupled", "--run", "step_25mm_60kmh_coupled",
                                         "--run", "step_12mm_60kmh_coupled", "--run", "smooth_16.7mps_coupled",
                                         "--quiet", "--threads", "1"};
  std::vector<std::string> a = {"run", experiment, "--out", si.string()};
  a.insert(a.end(), runs.begin(), runs.end());
  CliResult r = s.Run(a);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> b = {"run", experiment, "--out", us.string(), "--units", "us"};
  b.insert(b.end(), runs.begin(), runs.end());
  r = s.Run(b);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  // summary.csv: SI column names (none in US units); the same run in US units.
  const auto [hs, rs] = HeaderAndRow(si / "summary.csv", 0);
  const auto [hu, ru] = HeaderAndRow(us / "summary.csv", 0);
  for (const char* c : {"speed_kmh", "peak_wheel_station_m", "peak_wheel_force_kN", "peak_deflection_mm",
                        "peak_axle_frame_mm", "G1_peak_mm", "moment_peak_kNm", "shear_peak_kN",
                        "reaction_static_kN", "acceleration_peak_m_s2"})
    EXPECT_TRUE(Has(hs, c)) << c;
  for (const std::string& c : hs)
    for (const char* u : {"_in", "_ft", "_lbf", "_kip", "_kipft", "_mph", "_g"})
      EXPECT_FALSE(c.ends_with(u)) << c;
  ASSERT_EQ(hs.size(), hu.size());
  ASSERT_EQ(rs[0], "smooth_60kmh_coupled");
  ASSERT_EQ(ru[0], "smooth_60kmh_coupled");
  // Value pairs: SI column, US column, US → SI factor (exact unit definitions).
  constexpr double kIn = 0.0254, kFt = 0.3048, kLbf = 0.45359237 * 9.80665, kMph = 0.44704;
  const std::tuple<const char*, const char*, double> pairs[] = {
      {"speed_kmh", "speed_mph", kMph * 3.6},
      {"peak_wheel_station_m", "peak_wheel_station_ft", kFt},
      {"peak_wheel_force_kN", "peak_wheel_force_lbf", kLbf / 1e3},
      {"peak_deflection_mm", "peak_deflection_in", kIn * 1e3},
      {"moment_peak_kNm", "moment_peak_kipft", kLbf * kFt},
      {"reaction_static_kN", "reaction_static_kip", kLbf},
      {"acceleration_peak_m_s2", "acceleration_peak_g", 9.80665},
      {"G1_dynamic_amplification", "G1_dynamic_amplification", 1.0}};
  auto at = [](const std::vector<std::string>& h, const std::vector<std::string>& row, const std::string& c) {
    const auto k = static_cast<std::size_t>(std::find(h.begin(), h.end(), c) - h.begin());
    EXPECT_LT(k, row.size()) << c;
    return k < row.size() ? std::stod(row[k]) : NAN;
  };
  // Both are printed to 6 significant digits: equal to 1e-5 relative after conversion.
  constexpr double kSixDigits = 1e-5;
  for (const auto& [c_si, c_us, f] : pairs) {
    const double v_si = at(hs, rs, c_si), v_us = at(hu, ru, c_us);
    EXPECT_NEAR(v_si, v_us * f, kSixDigits * std::abs(v_si)) << c_si << " vs " << c_us;
  }
  EXPECT_NEAR(at(hs, rs, "speed_kmh"), 60.0, 1e-9);

  // Run CSVs: SI columns and values; the m/s run keeps its speed as typed.
  EXPECT_TRUE(fs::exists(si / "runs/smooth_16.7mps_coupled.csv"));
  const auto [ts, ts_row] = HeaderAndRow(si / "runs/step_25mm_60kmh_coupled.csv", 3000);
  const auto [tu, tu_row] = HeaderAndRow(us / "runs/step_25mm_60kmh_coupled.csv", 3000);
  ASSERT_EQ(ts.size(), tu.size());
  for (const char* c : {"t_s", "front_station_m", "W1R_force_kN", "G1_defl_mm", "S1R_suspension_mm",
                        "G1_moment_kNm", "A1_reaction_kN"})
    EXPECT_TRUE(Has(ts, c)) << c;
  EXPECT_TRUE(Has(tu, "G1_defl_in") && Has(tu, "W1R_force_lbf") && Has(tu, "front_station_ft"));
  // (7 significant digits in the run CSVs)
  EXPECT_NEAR(at(ts, ts_row, "G1_defl_mm"), at(tu, tu_row, "G1_defl_in") * kIn * 1e3, 1e-6 * std::abs(at(ts, ts_row, "G1_defl_mm")));
  EXPECT_NEAR(at(ts, ts_row, "W1R_force_kN"), at(tu, tu_row, "W1R_force_lbf") * kLbf / 1e3, 1e-6 * at(ts, ts_row, "W1R_force_kN"));

  // The SI run CSV is valid measured input (vbi diagnose): its channels read back in SI,
  // the girder-response columns skipped.
  const vbi::MeasuredData md = vbi::ReadMeasuredData(si / "runs/step_25mm_60kmh_coupled.csv",
      vbi::ModelChannels::Of(vbi::LoadVehicleFile(kSource / "vehicles/class_III.toml"), {"G1", "G2"}));
  ASSERT_NE(md.Find("G1"), nullptr);
  EXPECT_NEAR(md.Find("G1")->values[3000], at(ts, ts_row, "G1_defl_mm") * 1e-3, 1e-12);
  EXPECT_NE(md.Find("W1R"), nullptr);
  EXPECT_TRUE(md.front_station.has_value());
  EXPECT_TRUE(Has(md.skipped, "G1_moment_kNm"));
  EXPECT_TRUE(Has(md.skipped, "A1_defl_mm"));

  // Report and plots speak SI.
  const std::string report = ReadAll(si / "report.md");
  EXPECT_TRUE(Contains(report, "30.0 m + 30.0 m"));
  EXPECT_TRUE(Contains(report, "peak deflection [mm]"));
  EXPECT_TRUE(Contains(report, "| vehicle | bump | speed [km/h] |"));
  EXPECT_FALSE(Contains(report, " ft"));
  EXPECT_TRUE(Contains(ReadAll(us / "report.md"), "98.4 ft + 98.4 ft"));
  const std::string plots = ReadAll(si / "plots/plots.gp");
  EXPECT_TRUE(Contains(plots, "'speed [km/h]'"));
  EXPECT_TRUE(Contains(plots, "'tyre force [kN]'"));
  EXPECT_TRUE(Contains(plots, "'station along the route [m] (deck between the orange lines)'"));
  EXPECT_TRUE(Contains(ReadAll(si / "max_bump_height.csv"), "vehicle,speed_kmh,limit,max_height_mm,"));
  EXPECT_TRUE(Contains(ReadAll(us / "model/overlay.toml"), "\"experiment.output.units\" = \"us\""));
}

TEST(CliUnits, VehicleInOneSystemAndABadUnitsValueIsRefused) {
  Sandbox s;
  CliResult r = s.Run({"vehicle", (kSource / "vehicles/class_III.toml").string(), "--units", "si"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* c : {"mass_kg", "roll_I_kg*m^2", "x_cg_m", "static_kN", "stiffness_kN/m", "damping_kN*s/m"})
    EXPECT_TRUE(Contains(r.out, c));
  EXPECT_FALSE(Contains(r.out, "lbf"));
  r = s.Run({"vehicle", (kSource / "vehicles/class_III.toml").string()});  // the file is in US units
  EXPECT_TRUE(Contains(r.out, "mass_lbm") && Contains(r.out, "roll_I_lbm*ft^2") && Contains(r.out, "static_lbf"));
  EXPECT_FALSE(Contains(r.out, "kg"));
  r = s.Run({"run", s.experiment().string(), "--units", "metric", "--out", s.out().string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(s.NoOutputLeft());
}

// ------------------------------------------- every command as safe as `vbi run` (issue 17)

// `vbi synthesize` of the sandbox's brushy_creek.toml, run N_30mph_coupled, to `out`.
std::vector<std::string> SynthArgs(const Sandbox& s, const fs::path& out, std::vector<std::string> more = {}) {
  std::vector<std::string> a = {"synthesize", s.experiment().string(), "--run", "N_30mph_coupled",
                                "--out", out.string()};
  // Two channels at 200 Hz (a small record) unless the test sets them.
  for (const char* o : {"--channels", "--rate"})
    if (std::find(more.begin(), more.end(), o) == more.end())
      a.insert(a.end(), {o, std::string(o) == "--rate" ? "200" : "G1,S1"});
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// Hidden entries (staging, lock) beside the sandbox's files.
std::vector<std::string> HiddenIn(const fs::path& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().starts_with(".")) v.push_back(e.path().filename().string());
  return v;
}

// Item 1: a single output file follows the output-folder rules.
TEST(CliOutputFile, SynthesizeWritesOnlyANewFileOrOneItWrote) {
  Sandbox s;
  const fs::path csv = s.root() / "rec.csv";
  std::ofstream(s.root() / "rec.csv.tmp") << "the user's own\n";  // used to be taken and removed
  CliResult r = s.Run(SynthArgs(s, csv));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(ReadAll(csv).starts_with("# SYNTHETIC record, not a measurement: made by vbi synthesize"));
  EXPECT_EQ(ReadAll(s.root() / "rec.csv.tmp"), "the user's own\n");
  r = s.Run(SynthArgs(s, csv));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, csv.string() + ": exists; use --force to overwrite it"));
  r = s.Run(SynthArgs(s, csv, {"--force", "--seed", "2"}));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(ReadAll(csv), "seed 2"));

  // Refused even with --force, and left as they were: a FIFO (a device node alike), a file
  // vbi did not write, the command's own experiment file, a folder, an empty name.
  ASSERT_EQ(::mkfifo((s.root() / "fifo").c_str(), 0600), 0);
  r = s.Run(SynthArgs(s, s.root() / "fifo", {"--force"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "is not a regular file"));
  EXPECT_TRUE(fs::is_fifo(s.root() / "fifo"));
  std::ofstream(s.root() / "mine.csv") << "t_s,G1[mm]\n0,1\n";
  r = s.Run(SynthArgs(s, s.root() / "mine.csv", {"--force"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "not a file this vbi command wrote"));
  EXPECT_EQ(ReadAll(s.root() / "mine.csv"), "t_s,G1[mm]\n0,1\n");
  const std::string experiment = ReadAll(s.experiment());
  r = s.Run(SynthArgs(s, s.experiment(), {"--force"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "is an input of this command"));
  EXPECT_EQ(ReadAll(s.experiment()), experiment);
  fs::create_directories(s.root() / "dir");
  r = s.Run(SynthArgs(s, s.root() / "dir", {"--force"}));
  EXPECT_EQ(r.exit_code, 2) << r.err;  // was an internal error, leaving dir.tmp
  EXPECT_TRUE(Contains(r.err, "is a folder, not a file"));
  EXPECT_FALSE(fs::exists(s.root() / "dir.tmp"));
  r = s.Run(SynthArgs(s, ""));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "--out"));
  EXPECT_FALSE(fs::exists(kSource / ".tmp"));
  EXPECT_TRUE(HiddenIn(s.root()).empty()) << fmt::format("{}", fmt::join(HiddenIn(s.root()), " "));

  // A killed run's staging file is removed by the next run to that file.
  std::ofstream(s.root() / ".new.csv.partial-99999-deadbeef") << std::string(4096, 'x');
  r = s.Run(SynthArgs(s, s.root() / "new.csv"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(HiddenIn(s.root()).empty()) << fmt::format("{}", fmt::join(HiddenIn(s.root()), " "));
}

TEST(CliOutputFile, TwoSynthesizeRunsToOneNewFileCannotBothSucceed) {
  Sandbox s;
  const fs::path csv = s.root() / "both.csv";
  std::string one;
  for (const auto& a : SynthArgs(s, csv)) one += " " + Quote(a);
  const std::string cmd = fmt::format("cd {} && ( {} {} > {} 2>&1 & {} {} > {} 2>&1 & wait )", Quote(kSource.string()),
                                      Quote(CliPath().string()), one, Quote((s.root() / "a.txt").string()),
                                      Quote(CliPath().string()), one, Quote((s.root() / "b.txt").string()));
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string a = ReadAll(s.root() / "a.txt"), b = ReadAll(s.root() / "b.txt");
  const int wrote = (a.find("wrote ") != std::string::npos) + (b.find("wrote ") != std::string::npos);
  EXPECT_EQ(wrote, 1) << a << "\n---\n" << b;
  EXPECT_TRUE(Contains(a + b, "error: "));
  EXPECT_TRUE(ReadAll(csv).starts_with("# SYNTHETIC"));
}

// Item 2: the output's size is checked before anything runs.
TEST(CliLimits, SynthesizeRateAndImpactSamplesAreBoundedBeforeAnythingRuns) {
  Sandbox s;
  const fs::path csv = s.root() / "big.csv";
  for (const char* rate : {"1e9", "inf"}) {
    const CliResult r = s.Run(SynthArgs(s, csv, {"--rate", rate}));
    EXPECT_EQ(r.exit_code, 2) << rate;
    EXPECT_TRUE(Contains(r.err, "--rate")) << rate;
  }
  CliResult r = s.Run(SynthArgs(s, csv, {"--rate", "1e5", "--set", "experiment.solver.max_history_mb=1"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "more than the limit [solver] max_history_mb = 1"));
  EXPECT_FALSE(fs::exists(csv));
  const std::string bridge = (kSource / "bridges/brushy_creek.toml").string();
  const std::string truck = (kSource / "vehicles/brushy_creek_truck.toml").string();
  const fs::path out = s.root() / "impact";
  r = s.Run({"impact", bridge, "--vehicle", truck, "--samples", "1000000000", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--samples"));
  r = s.Run({"impact", bridge, "--vehicle", truck, "--samples", "90000", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "810000 crossings; at most 100000 samples and 200000 crossings"));
  EXPECT_FALSE(fs::exists(out));
}

// Item 3: option values that would make a record no tool can use.
TEST(CliSynthesize, OptionValuesThatMakeUnusableRecordsAreRefused) {
  Sandbox s;
  const fs::path csv = s.root() / "r.csv";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--noise", "nan"}, "--noise"},
      {{"--offset", "nan"}, "--offset"},
      {{"--offset", "inf"}, "--offset"},
      {{"--offset", "1e20"}, "--offset"},
      {{"--t-begin", "1000"}, "--t-begin 1000 s: after the end of the run"},
      {{"--rate", "1e-9"}, "a record needs at least 2"},
      {{"--channels", ""}, "--channels"},
      {{"--channels", "G1,G1"}, "\"G1\" is listed twice"},
      {{"--channels", "G1,,S1"}, "an empty item"},
      {{"--channels", "G9"}, "channel \"G9\" is not one of this model's"},
  };
  for (const auto& [more, message] : cases) {
    SCOPED_TRACE(fmt::format("{}", fmt::join(more, " ")));
    const CliResult r = s.Run(SynthArgs(s, csv, more));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, message));
    EXPECT_FALSE(fs::exists(csv));
  }
}

// Item 4: names that become column headers and file names follow one rule.
TEST(CliNames, GaugeAndAxleNamesThatWouldBreakACsvAreRefused) {
  Sandbox s;
  for (const std::string set : {"bridge.gauge[0].name=G1,evil", "bridge.gauge[0].name=G1\nx",
                                "vehicle.axle[0].name=front axle", "bridge.section[0].name=../x"}) {
    SCOPED_TRACE(set);
    const CliResult r = s.Run(RunArgs(s, s.out(), {"--run", "N_30mph_coupled", "--set", set}));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "--set"));
    EXPECT_TRUE(Contains(r.err, "is not allowed in a name") || Contains(r.err, "must not contain \"..\""));
    EXPECT_TRUE(s.NoOutputLeft());
  }
  const fs::path bridge = s.root() / "bridges/brushy_creek.toml";
  s.Edit(bridge, "name = \"G1\"", "name = \"G1;2\"");
  const CliResult r = s.Run({"check", bridge.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, At(bridge, s.LineOf(bridge, "G1;2")) + "gauge[0].name"));
}

// Item 5: every option value gets a located message and exit 2, never an internal error.
TEST(CliOptions, BadNumbersAreLocatedInputErrors) {
  Sandbox s;
  const std::string exp = s.experiment().string(), bridge = (kSource / "bridges/brushy_creek.toml").string();
  const std::string truck = (kSource / "vehicles/brushy_creek_truck.toml").string();
  // (every output in the sandbox, should a value be accepted)
  const std::string out = s.out().string(), csv = (s.root() / "x.csv").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"diagnose", exp, "--measured-scales", exp, "--speeds", "abc"}, "--speeds: \"abc\": item \"abc\": must be a whole number"},
      {{"diagnose", exp, "--measured-scales", exp, "--speeds", "99999999999"}, "--speeds"},
      {{"diagnose", exp, "--measured-scales", exp, "--fit", "R-9"}, "--fit"},
      // (issue 16: held-out profiles must not be fitted on)
      {{"diagnose", exp, "--measured-scales", exp, "--fit", "R-1", "--validate", "R-2,R-1"},
       "--validate R-1: the profile is also in --fit R-1"},
      {{"synthesize", exp, "--run", "N_30mph_coupled", "--out", csv, "--seed", "-1"}, "--seed: \"-1\""},
      {{"impact", bridge, "--vehicle", truck, "--out", out, "--seed", "-1"}, "--seed: \"-1\""},
      {{"impact", bridge, "--vehicle", truck, "--out", out, "--speeds", "30 mph,abc"}, "--speeds"},
      {{"impact", bridge, "--vehicle", truck, "--out", out, "--classes", "A,Z"}, "--classes"},
      {{"impact", bridge, "--vehicle", truck, "--out", out, "--samples", "1e3"}, "--samples: \"1e3\""},
      {{"run", exp, "--out", out, "--threads", "0x10"}, "--threads: \"0x10\""},
      {{"run", exp, "--out", out, "--dt", "nan ms"}, "--dt"},
      {{"bench", exp, "--run", "N_30mph_coupled", "--repeat", "99999999999"}, "--repeat"},
      {{"modes", bridge, "--out", out, "--modes", "-3"}, "--modes"},
  };
  for (const auto& [args, message] : cases) {
    SCOPED_TRACE(fmt::format("{}", fmt::join(args, " ")));
    const CliResult r = s.Run(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, message));
  }
}

// Item 6: one output-folder rule for every command.
TEST(CliOutput, ProfileReplacesAnOutFolderOnlyWithForce) {
  Sandbox s;
  const fs::path out = s.root() / "p";
  const std::vector<std::string> args = {"profile", (kSource / "experiments/i35_pavement.toml").string(),
                                         "--profile", "R1", "--out", out.string()};
  ASSERT_EQ(s.Run(args).exit_code, 0);
  CliResult r = s.Run(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "output exists; use --force"));
  std::vector<std::string> forced = args;
  forced.push_back("--force");
  r = s.Run(forced);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Item 7: an --overlay file's experiment is used or the mismatch refused, never ignored.
TEST(CliOverlay, AnOverlayFileOfAnotherExperimentIsRefused) {
  Sandbox s;
  fs::copy_file(s.experiment(), s.root() / "experiments/other.toml");  // another file, alike
  s.Write("other.toml", "kind = \"overlay\"\nexperiment = \"experiments/other.toml\"\n[set]\n"
                        "\"bridge.damping.ratio\" = \"3 %\"\n");
  s.Write("bridge.toml", "kind = \"overlay\"\nexperiment = \"bridges/brushy_creek.toml\"\n[set]\n"
                         "\"bridge.damping.ratio\" = \"3 %\"\n");
  s.Write("same.toml", "kind = \"overlay\"\nexperiment = \"experiments/brushy_creek.toml\"\n[set]\n"
                       "\"bridge.damping.ratio\" = \"3 %\"\n");
  for (const char* f : {"other.toml", "bridge.toml"}) {
    SCOPED_TRACE(f);
    const std::string ov = (s.root() / f).string();
    CliResult r = s.Run(RunArgs(s, s.out(), {"--run", "N_30mph_coupled", "--overlay", ov}));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "--overlay " + ov + ": its experiment = "));
    EXPECT_TRUE(Contains(r.err, "is not the experiment this command runs"));
    EXPECT_TRUE(s.NoOutputLeft());
    r = s.Run({"check", s.experiment().string(), "--overlay", ov});
    EXPECT_EQ(r.exit_code, 2) << r.err;
  }
  const CliResult r = s.Run({"check", s.experiment().string(), "--overlay", (s.root() / "same.toml").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Item 8: the smaller ones.
TEST(CliSmaller, HugeFieldsBomTinySpacingOverflowAndImpactLocations) {
  Sandbox s;
  auto profile = [&](const std::string& name, const std::string& text) {
    s.Write(name, text);
    return s.Run({"profile", (s.root() / name).string(), "--out", (s.root() / ("p_" + name)).string()});
  };
  std::string rows = "station_m,elevation_mm\n";
  for (int i = 0; i < 400; ++i) rows += fmt::format("{},{}\n", 0.25 * i, (i * 7919 % 13) * 0.1);
  // A byte-order mark is accepted.
  CliResult r = profile("bom.csv", "\xEF\xBB\xBF" + rows);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // A huge field is cut in the message.
  r = profile("huge.csv", rows + "100," + std::string(5'000'000, '9') + "x\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LT(r.err.size(), 1000u);
  EXPECT_TRUE(Contains(r.err, "huge.csv:402"));
  // An elevation that overflows the PSD is refused where it is.
  r = profile("big.csv", rows + "100,1e308\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "big.csv:402: elevation 1e308 is beyond"));
  // Samples 2.5e-8 m apart: a warning, sampled at 1 mm; no class fit from 3.33e4 cycles/m.
  std::string fine = "station_m,elevation_mm\n";
  for (int i = 0; i < 400; ++i) fine += fmt::format("{:.10g},{}\n", 2.5e-8 * i, (i * 7919 % 13) * 0.1);
  r = profile("fine.csv", fine);
  EXPECT_EQ(r.exit_code, 2) << r.out;  // 10 um long: too short to sample at 1 mm
  EXPECT_TRUE(Contains(r.err, "finer than a tyre resolves"));
  EXPECT_TRUE(Contains(r.err, "too short to sample"));
  // vbi impact: an error of a generated key points at the option, not at a staging file.
  r = s.Run({"impact", (kSource / "bridges/brushy_creek.toml").string(), "--vehicle",
             (kSource / "vehicles/brushy_creek_truck.toml").string(), "--dt", "20 ms", "--samples", "1",
             "--classes", "A", "--speeds", "30 mph", "--out", (s.root() / "im").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "--dt (solver.time_step of the generated experiment): solver.time_step = \"0.02 s\""));
  EXPECT_FALSE(Contains(r.err, ".partial-"));
}

// ------------------------------------------- every option of every command, with bad values
// The options are read from the CLI's own help (`vbi --help`, `vbi COMMAND --help`: CLI11's
// list), so a new option is walked without touching this test; a new command must be given
// its base arguments below (EveryCommandIsWalked fails until it is). Each bad value must give
// exit 2 and a message naming the option, never an internal error. The base arguments are
// valid but fail late (an existing output that is not vbi's, a malformed measured file, a run
// pattern that names three runs), so a bad value that is not refused does not run anything
// and shows as a message without the option's name.

struct Walked {
  std::vector<std::string> positionals;
  std::vector<std::pair<std::string, std::string>> options;  // replaced when walked
};

// `vbi COMMAND --help`: the options that take a value ("--noise FLOAT:NUMBER  ...").
std::vector<std::string> ValueOptions(const Sandbox& s, const std::string& command) {
  const CliResult r = s.Run({command, "--help"});
  std::vector<std::string> out;
  std::stringstream ss(r.out);
  for (std::string line; std::getline(ss, line);) {
    // "  --noise FLOAT:NUMBER   noise ...": the type follows the name after one space (a
    // flag's description starts in the description column).
    const std::size_t b = line.find_first_not_of(' '), e = line.find(' ', b);
    if (b != 2 || line.compare(2, 2, "--") != 0 || e == std::string::npos || e + 1 >= line.size() ||
        line[e + 1] == ' ' || !std::isupper(static_cast<unsigned char>(line[e + 1])))
      continue;
    out.push_back(line.substr(b, e - b));
  }
  return out;
}

std::vector<std::string> Commands(const Sandbox& s) {
  const CliResult r = s.Run({"--help"});
  std::vector<std::string> out;
  std::stringstream ss(r.out);
  bool in = false;
  for (std::string line; std::getline(ss, line);) {
    if (line.starts_with("Subcommands:")) in = true;
    else if (in && line.starts_with("  ") && line.size() > 2 && line[2] != ' ') {
      std::stringstream ls(line);
      std::string name;
      ls >> name;
      out.push_back(name);
    }
  }
  return out;
}

// Base arguments of each command, in sandbox `s` (see above).
std::map<std::string, Walked> Bases(const Sandbox& s) {
  const std::string exp = s.experiment().string(), bridge = (s.root() / "bridges/brushy_creek.toml").string();
  const std::string truck = s.vehicle().string(), theirs = (s.root() / "theirs").string();
  return {
      {"run", {{exp}, {{"--run", "N_30mph_coupled"}, {"--out", theirs}}}},
      {"modes", {{bridge}, {{"--out", theirs}}}},
      {"influence", {{bridge}, {{"--out", theirs}}}},
      {"vehicle", {{truck}, {}}},
      {"keys", {{}, {}}},
      {"check", {{exp}, {}}},
      {"bench", {{exp}, {{"--run", "N_30mph_*"}}}},
      {"diagnose", {{exp}, {{"--run", "N_30mph_coupled"}, {"--measured", (s.root() / "bad.csv").string()},
                           {"--out", (s.root() / "diag").string()}}}},
      {"synthesize", {{exp}, {{"--run", "N_30mph_coupled"}, {"--channels", "G1"}, {"--rate", "100"},
                             {"--out", (s.root() / "theirs.csv").string()}}}},
      {"impact", {{bridge}, {{"--vehicle", truck}, {"--samples", "1"}, {"--classes", "A"}, {"--speeds", "30 mph"},
                             {"--out", theirs}}}},
      {"profile", {{(kSource / "experiments/i35_pavement.toml").string()}, {{"--profile", "R1"}, {"--out", theirs}}}},
  };
}

// Values some options accept (a clock offset may be negative; a class list is checked
// against the observations later; a key to remove "if present").
bool Accepted(const std::string& command, const std::string& option, const std::string& value) {
  static const std::set<std::tuple<std::string, std::string, std::string>> ok = {
      {"synthesize", "--offset", "-1"}, {"synthesize", "--t-begin", "-1"},
  };
  if (ok.count({command, option, value})) return true;
  // vbi diagnose reads the records before it checks run and candidate names (its own issue).
  if (command == "diagnose" && (option == "--run" || option == "--candidates")) return !value.empty();
  return command == "diagnose" && option == "--classes" && !value.empty();
}

class CliEveryOption : public ::testing::TestWithParam<std::string> {};

TEST_P(CliEveryOption, BadValuesExitTwoNamingTheOption) {
  Sandbox s;
  const std::string command = GetParam();
  fs::create_directories(s.root() / "theirs");
  std::ofstream(s.root() / "theirs/thesis.tex") << "not vbi's\n";
  std::ofstream(s.root() / "theirs.csv") << "not vbi's\n";
  s.Write("bad.csv", "t_s,G1[mm]\n0.0,0.1\n0.1,\n");
  const std::map<std::string, Walked> bases = Bases(s);
  ASSERT_TRUE(bases.count(command)) << command;
  const Walked& base = bases.at(command);
  const std::string folder = (s.root() / "experiments").string();
  const std::vector<std::string> values = {"", "nan", "inf", "-1", "1e400", "99999999999999999999", "abc", "0x10",
                                           "5 kg", folder};  // (5 kg: a wrong unit wherever a unit is asked)
  int walked = 0;
  for (const std::string& option : ValueOptions(s, command)) {
    for (const std::string& value : values) {
      // An output path is any new name: only an empty one and an existing folder are wrong.
      if (option == "--out" && value != "" && value != folder) continue;
      std::vector<std::string> args = {command};
      args.insert(args.end(), base.positionals.begin(), base.positionals.end());
      for (const auto& [o, v] : base.options)
        if (o != option) args.insert(args.end(), {o, v});
      args.insert(args.end(), {option, value});
      SCOPED_TRACE(fmt::format("vbi {}", fmt::join(args, " ")));
      const CliResult r = s.Run(args);
      ++walked;
      EXPECT_NE(r.exit_code, 4) << r.err;
      EXPECT_FALSE(Contains(r.err, "internal error"));
      if (Accepted(command, option, value)) continue;
      EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
      EXPECT_TRUE(Contains(r.err, option) || (value == folder && Contains(r.err, folder)));
      EXPECT_LT(r.err.size(), 2000u) << "a message echoes at most a cut value";
    }
  }
  if (command != "keys") EXPECT_GT(walked, 0);
  EXPECT_EQ(ReadAll(s.root() / "theirs/thesis.tex"), "not vbi's\n");
  EXPECT_EQ(ReadAll(s.root() / "theirs.csv"), "not vbi's\n");
}

INSTANTIATE_TEST_SUITE_P(Commands, CliEveryOption,
                         ::testing::Values("run", "modes", "influence", "vehicle", "keys", "check", "bench",
                                           "diagnose", "synthesize", "impact", "profile"));

TEST(CliEveryCommand, EveryCommandIsWalked) {
  Sandbox s;
  const std::map<std::string, Walked> bases = Bases(s);
  for (const std::string& c : Commands(s)) EXPECT_TRUE(bases.count(c)) << "vbi " << c << ": add its base arguments";
  EXPECT_EQ(Commands(s).size(), bases.size());
}

}  // namespace
