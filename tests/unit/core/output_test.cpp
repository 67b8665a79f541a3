// output_test.cpp — OutputDir: normalised targets, atomic and exclusive replacement, the
// marker rule, recovery after a kill between the two renames, stale staging folders, and
// unwritable places as input errors. OutputFile: the same rules for a single output file
// (only a regular file that begins with the command's signature is replaced, never an input).
#include "vbi/core/output.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include "vbi/core/error.hpp"

namespace {
namespace fs = std::filesystem;
using vbi::InputError;
using vbi::OutputDir;
using vbi::OutputFile;

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A scratch folder, removed at the end; the test's working directory restored.
struct Scratch {
  fs::path root, cwd = fs::current_path();
  Scratch() {
    root = fs::temp_directory_path() /
           fmt::format("vbi_output_{}_{}", ::testing::UnitTest::GetInstance()->current_test_info()->name(),
                       ::getpid());
    fs::remove_all(root);
    fs::create_directories(root);
  }
  ~Scratch() {
    fs::current_path(cwd);
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  // Entries of root other than `keep` (staging, aside and lock files left behind).
  std::vector<std::string> Hidden() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(root))
      if (e.path().filename().string().starts_with(".")) out.push_back(e.path().filename().string());
    return out;
  }
};

void WriteOutput(const fs::path& target, bool force, const std::string& text) {
  OutputDir out(target, force);
  out.Open("result.txt") << text;
  out.Commit();
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// The InputError `f` throws in another process (a fork: flock locks belong to the open file,
// not the thread); "(no InputError)" if it throws none.
std::string ErrorInAnotherProcess(const fs::path& scratch, const std::function<void()>& f) {
  const fs::path file = scratch / "child.txt";
  const pid_t child = ::fork();
  if (child == 0) {
    std::ofstream(file) << ErrorOf(f);
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const std::string e = ReadAll(file);
  fs::remove(file);
  return e;
}

TEST(core_OutputDir, TrailingSlashAndDotNameTheFolderItself) {
  Scratch s;
  WriteOutput(s.root / "out", false, "first\n");
  // `--out DIR/ --force` used to stage inside DIR, delete it and write nothing.
  WriteOutput(fs::path((s.root / "out").string() + "/"), true, "second\n");
  EXPECT_EQ(ReadAll(s.root / "out/result.txt"), "second\n");
  EXPECT_TRUE(fs::exists(s.root / "out" / OutputDir::kMarker));
  WriteOutput(s.root / "out/./", true, "third\n");
  EXPECT_EQ(ReadAll(s.root / "out/result.txt"), "third\n");
  EXPECT_TRUE(s.Hidden().empty()) << fmt::format("{}", fmt::join(s.Hidden(), " "));
}

TEST(core_OutputDir, RefusesTheFolderThatHoldsTheWorkingDirectory) {
  Scratch s;
  WriteOutput(s.root / "out", false, "keep\n");
  fs::create_directories(s.root / "out/sub");
  fs::current_path(s.root / "out/sub");
  EXPECT_NE(ErrorOf([] { WriteOutput("..", true, "x"); }).find("contains the current folder"), std::string::npos);
  fs::current_path(s.root / "out");
  // `--out . --force` used to empty the current folder.
  EXPECT_NE(ErrorOf([] { WriteOutput(".", true, "x"); }).find("contains the current folder"), std::string::npos);
  EXPECT_EQ(ReadAll(s.root / "out/result.txt"), "keep\n");
}

TEST(core_OutputDir, RefusesToReplaceWhatIsNotAVbiOutput) {
  Scratch s;
  fs::create_directories(s.root / "mine");
  std::ofstream(s.root / "mine/thesis.tex") << "years of work\n";
  const std::string e = ErrorOf([&] { WriteOutput(s.root / "mine", true, "x"); });
  EXPECT_NE(e.find("not a vbi output folder (no .vbi-output file); not replaced even with --force"),
            std::string::npos) << e;
  EXPECT_EQ(ReadAll(s.root / "mine/thesis.tex"), "years of work\n");
  std::ofstream(s.root / "file") << "a file\n";
  EXPECT_NE(ErrorOf([&] { WriteOutput(s.root / "file", true, "x"); }).find("is a file"), std::string::npos);
  // An empty folder is replaced; an existing one is refused without force.
  fs::create_directories(s.root / "empty");
  WriteOutput(s.root / "empty", true, "ok\n");
  EXPECT_NE(ErrorOf([&] { WriteOutput(s.root / "empty", false, "x"); }).find("output exists; use --force"),
            std::string::npos);
  EXPECT_TRUE(s.Hidden().empty());
}

TEST(core_OutputDir, UnwritablePlacesAreInputErrors) {
  Scratch s;
  std::ofstream(s.root / "f") << "x";
  for (const fs::path p : {fs::path("/dev/null/x"), fs::path("/proc/vbi_x"), s.root / "f/x", fs::path("")}) {
    SCOPED_TRACE(p.string());
    EXPECT_NE(ErrorOf([&] { WriteOutput(p, true, "x"); }), "(no InputError)");
  }
}

TEST(core_OutputDir, SecondWriterOfOneTargetFailsWithTheFirstsPid) {
  Scratch s;
  std::string e;
  {
    OutputDir first(s.root / "out", false);
    e = ErrorInAnotherProcess(s.root, [&] { OutputDir second(s.root / "out", false); });
    first.Open("result.txt") << "first\n";
    first.Commit();
  }
  EXPECT_NE(e.find(fmt::format("another vbi process (PID {}) is writing this output folder", ::getpid())),
            std::string::npos) << e;
  EXPECT_EQ(ReadAll(s.root / "out/result.txt"), "first\n");
  // The lock is released: the next writer succeeds.
  WriteOutput(s.root / "out", true, "next\n");
  EXPECT_EQ(ReadAll(s.root / "out/result.txt"), "next\n");
}

TEST(core_OutputDir, KillBetweenTheRenamesLosesNothingAndStaleStagingIsCleaned) {
  Scratch s;
  WriteOutput(s.root / "out", false, "old\n");
  // What a kill leaves: the old output renamed aside, a staging folder, a lock file (unlocked).
  fs::rename(s.root / "out", s.root / ".out.old-99999-0badf00d");
  fs::create_directories(s.root / ".out.partial-99999-deadbeef/runs");
  std::ofstream(s.root / ".out.lock") << "99999\n";
  // A folder of another target whose name merely starts alike is not touched.
  fs::create_directories(s.root / ".out.partial-x.partial-1-00000000");
  // The next writer restores the old output first, so without --force it exists ...
  EXPECT_NE(ErrorOf([&] { WriteOutput(s.root / "out", false, "x"); }).find("output exists"), std::string::npos);
  EXPECT_EQ(ReadAll(s.root / "out/result.txt"), "old\n");
  EXPECT_FALSE(fs::exists(s.root / ".out.old-99999-0badf00d"));
  EXPECT_FALSE(fs::exists(s.root / ".out.partial-99999-deadbeef"));  // the killed run's staging
  EXPECT_TRUE(fs::exists(s.root / ".out.partial-x.partial-1-00000000"));
  EXPECT_FALSE(fs::exists(s.root / ".out.lock"));
  // ... and with --force it is replaced.
  WriteOutput(s.root / "out", true, "new\n");
  EXPECT_EQ(ReadAll(s.root / "out/result.txt"), "new\n");
}

// ------------------------------------------------------------------------------ OutputFile

constexpr const char* kSig = "# made by vbi test";

void WriteFile(const fs::path& target, bool force, const std::string& text,
               const std::vector<fs::path>& inputs = {}) {
  OutputFile out(target, force, kSig, inputs);
  out.Write(std::string(kSig) + "\n" + text);
  out.Commit();
}

TEST(core_OutputFile, NewFileThenOnlyWithForceAndOnlyIfVbiWroteIt) {
  Scratch s;
  WriteFile(s.root / "sub/r.csv", false, "1\n");  // the folder is created
  EXPECT_EQ(ReadAll(s.root / "sub/r.csv"), std::string(kSig) + "\n1\n");
  EXPECT_NE(ErrorOf([&] { WriteFile(s.root / "sub/r.csv", false, "2\n"); }).find("exists; use --force"),
            std::string::npos);
  WriteFile(s.root / "sub/r.csv", true, "3\n");
  EXPECT_EQ(ReadAll(s.root / "sub/r.csv"), std::string(kSig) + "\n3\n");
  // A file vbi did not write, even with --force: kept.
  std::ofstream(s.root / "thesis.tex") << "years of work\n";
  const std::string e = ErrorOf([&] { WriteFile(s.root / "thesis.tex", true, "x"); });
  EXPECT_NE(e.find("not a file this vbi command wrote"), std::string::npos) << e;
  EXPECT_EQ(ReadAll(s.root / "thesis.tex"), "years of work\n");
  // An empty file holds nothing to lose.
  std::ofstream(s.root / "empty.csv").close();
  WriteFile(s.root / "empty.csv", true, "4\n");
  EXPECT_EQ(ReadAll(s.root / "empty.csv"), std::string(kSig) + "\n4\n");
  EXPECT_TRUE(s.Hidden().empty()) << fmt::format("{}", fmt::join(s.Hidden(), " "));
}

TEST(core_OutputFile, FoldersDevicesFifosLinksAndInputsAreRefused) {
  Scratch s;
  fs::create_directories(s.root / "dir");
  EXPECT_NE(ErrorOf([&] { WriteFile(s.root / "dir", true, "x"); }).find("is a folder, not a file"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { WriteFile(fs::path((s.root / "new").string() + "/"), true, "x"); }).find("names a folder"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { WriteFile("", true, "x"); }).find("empty path"), std::string::npos);
  ASSERT_EQ(::mkfifo((s.root / "fifo").c_str(), 0600), 0);
  EXPECT_NE(ErrorOf([&] { WriteFile(s.root / "fifo", true, "x"); }).find("not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(s.root / "fifo"));
  // A link to a device is resolved: the device is refused and stays one.
  fs::create_symlink("/dev/null", s.root / "null");
  EXPECT_NE(ErrorOf([&] { WriteFile(s.root / "null", true, "x"); }).find("not a regular file"), std::string::npos);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  // An input of the command, even one vbi wrote.
  WriteFile(s.root / "in.csv", false, "input\n");
  EXPECT_NE(ErrorOf([&] { WriteFile(s.root / "./in.csv", true, "x", {s.root / "in.csv"}); })
                .find("is an input of this command"),
            std::string::npos);
  EXPECT_EQ(ReadAll(s.root / "in.csv"), std::string(kSig) + "\ninput\n");
  // Places that cannot be created.
  for (const fs::path p : {fs::path("/dev/null/x"), fs::path("/proc/vbi_x"), s.root / "in.csv/x"})
    EXPECT_NE(ErrorOf([&] { WriteFile(p, true, "x"); }), "(no InputError)") << p;
  EXPECT_TRUE(s.Hidden().empty()) << fmt::format("{}", fmt::join(s.Hidden(), " "));
}

TEST(core_OutputFile, AUsersTmpFileIsNotTouchedAndAFailureLeavesNothing) {
  Scratch s;
  std::ofstream(s.root / "r.csv.tmp") << "mine\n";
  WriteFile(s.root / "r.csv", false, "1\n");
  EXPECT_EQ(ReadAll(s.root / "r.csv.tmp"), "mine\n");
  {
    OutputFile out(s.root / "r2.csv", false, kSig);
    out.Write("half");
    EXPECT_TRUE(fs::exists(out.staging()));
  }  // destroyed without Commit: a failed command
  EXPECT_FALSE(fs::exists(s.root / "r2.csv"));
  EXPECT_TRUE(s.Hidden().empty()) << fmt::format("{}", fmt::join(s.Hidden(), " "));
}

TEST(core_OutputFile, SecondWriterFailsAndAFileThatAppearsIsNotReplaced) {
  Scratch s;
  std::string e;
  {
    OutputFile first(s.root / "r.csv", false, kSig);
    e = ErrorInAnotherProcess(s.root, [&] { OutputFile second(s.root / "r.csv", false, kSig); });
    // Something else creates the file while the first computes: it is kept.
    std::ofstream(s.root / "r.csv") << "someone else's\n";
    first.Write("mine");
    EXPECT_NE(ErrorOf([&] { first.Commit(); }).find("exists; use --force"), std::string::npos);
  }
  EXPECT_NE(e.find(fmt::format("another vbi process (PID {}) is writing this output file", ::getpid())),
            std::string::npos) << e;
  EXPECT_EQ(ReadAll(s.root / "r.csv"), "someone else's\n");
  EXPECT_TRUE(s.Hidden().empty()) << fmt::format("{}", fmt::join(s.Hidden(), " "));
}

TEST(core_OutputFile, AKilledRunsStagingFileIsRemovedByTheNextOne) {
  Scratch s;
  std::ofstream(s.root / ".r.csv.partial-99999-deadbeef") << std::string(1000, 'x');
  std::ofstream(s.root / ".r.csv.lock") << "99999\n";
  WriteFile(s.root / "r.csv", false, "1\n");
  EXPECT_TRUE(s.Hidden().empty()) << fmt::format("{}", fmt::join(s.Hidden(), " "));
}

}  // namespace
