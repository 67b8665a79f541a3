#include "vbi/core/output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <random>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "vbi/core/error.hpp"

namespace vbi {
namespace fs = std::filesystem;

namespace {

// `p` absolute, lexically normal, without a trailing separator, its existing part with
// symlinks resolved: "out/", "out/.", "x/../out" and "./out" all name the same folder.
fs::path Normalise(const fs::path& p) {
  fs::path a = fs::absolute(p).lexically_normal();
  while (!a.has_filename() && a != a.root_path()) a = a.parent_path();
  std::error_code ec;
  fs::path c = fs::weakly_canonical(a, ec);
  if (ec) return a;
  while (!c.has_filename() && c != c.root_path()) c = c.parent_path();
  return c;
}

// True if `inner` is `outer` or lies inside it (both normalised).
bool Within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin(), o = outer.begin();
  for (; o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

// The tail of a staging or aside name: "PID-XXXXXXXX" (this version) or "XXXXXXXX" (older
// versions, `legacy`); anything else belongs to another target (e.g. one named "a.partial-b").
bool IsOurTail(const std::string& t, bool* legacy) {
  auto hex8 = [](std::string_view h) {
    return h.size() == 8 && h.find_first_not_of("0123456789abcdef") == std::string_view::npos;
  };
  const std::size_t dash = t.find('-');
  *legacy = dash == std::string::npos;
  if (*legacy) return hex8(t);
  return dash > 0 && t.find_first_not_of("0123456789") == dash && hex8(std::string_view(t).substr(dash + 1));
}

// Under the lock of target `name` in `parent`: removes every staging entry ".NAME.partial-PID-X"
// (a killed run's: its writer would hold the lock). Older vbi versions named staging folders
// ".NAME.partial-XXXXXXXX" and took no lock: such a folder may belong to a live old process,
// so it is removed only after an hour.
void RemoveStalePartials(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  const std::string partial = "." + name + ".partial-";
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string f = e.path().filename().string();
    bool legacy = false;
    if (!f.starts_with(partial) || !IsOurTail(f.substr(partial.size()), &legacy)) continue;
    if (legacy) {
      const auto age = fs::file_time_type::clock::now() - fs::last_write_time(e.path(), ec);
      if (ec || age < std::chrono::hours(1)) continue;
    }
    stale.push_back(e.path());
  }
  for (const auto& p : stale) fs::remove_all(p, ec);
}

std::string Hex() {
  std::random_device rd;
  return fmt::format("{:08x}", rd());
}

// flock() on ".NAME.lock": released by the kernel when the process dies, so a killed run never
// blocks the next one. The file is unlinked on release; the inode check below makes sure the
// lock held is on the file that is still at that path (a release may unlink it under us).
int LockBeside(const fs::path& lock_path, const std::string& shown, const char* what) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(fmt::format("{}: cannot write in {}: {}", shown,
                                   lock_path.parent_path().string(), std::strerror(errno)));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char buf[32] = {};
      const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
      ::close(fd);
      const std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "?";
      throw InputError(fmt::format(
          "{}: another vbi process (PID {}) is writing this {} (lock {}); wait for it "
          "to finish or choose another --out",
          shown, pid.substr(0, pid.find('\n')), what, lock_path.string()));
    }
    struct stat held {}, at_path {};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path.c_str(), &at_path) == 0 &&
        held.st_ino == at_path.st_ino && held.st_dev == at_path.st_dev) {
      const std::string pid = fmt::format("{}\n", ::getpid());
      if (::ftruncate(fd, 0) == 0 && ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
        // The PID is only for the message of a second process; the lock holds without it.
      }
      return fd;
    }
    ::close(fd);  // the file was unlinked by its previous holder: lock the new one
  }
  throw InputError(fmt::format("{}: cannot lock {}", shown, lock_path.string()));
}

// Creates the target's folder and takes the lock ".NAME.lock" beside the (normalised) target;
// returns the lock's descriptor and sets `*lock_path`.
int LockTarget(const fs::path& target, const std::string& shown, const char* what, fs::path* lock_path) {
  const fs::path parent = target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(fmt::format("{}: cannot create the folder {}: {}", shown, parent.string(),
                                 ec ? ec.message() : "not a folder"));
  *lock_path = parent / fmt::format(".{}.lock", target.filename().string());
  return LockBeside(*lock_path, shown, what);
}

}  // namespace

bool IsReplaceableOutput(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  if (fs::is_empty(dir, ec)) return true;
  auto has = [&](const char* f) { return fs::exists(dir / f, ec); };
  return has(OutputDir::kMarker) || (has("report.md") && has("model")) ||
         (has("modes.csv") && has("mode_shapes.csv")) || has("diagnosis.json");
}

OutputDir::OutputDir(fs::path target, bool force) : shown_(target.string()), force_(force) {
  if (target.empty()) throw InputError("output folder: empty path; give a folder, e.g. --out out/x");
  target_ = Normalise(target);
  if (target_ == target_.root_path())
    throw InputError(fmt::format("{}: the root folder cannot be an output folder", shown_));
  const fs::path parent = target_.parent_path();
  const std::string name = target_.filename().string();
  lock_fd_ = LockTarget(target_, shown_, "output folder", &lock_path_);
  std::error_code ec;
  try {
    CleanStale();
    CheckReplaceable();
    staging_ = parent / fmt::format(".{}.partial-{}-{}", name, ::getpid(), Hex());
    if (!fs::create_directory(staging_, ec) || ec)
      throw InputError(fmt::format("{}: cannot write in {}: {}", shown_, parent.string(),
                                   ec ? ec.message() : "exists"));
    std::ofstream marker(staging_ / kMarker);
    marker << "vbi output folder: `vbi ... --force` may replace it (src/vbi/core/output.hpp)\n";
    if (!marker) throw InputError(fmt::format("{}: cannot write in {}", shown_, staging_.string()));
  } catch (...) {
    if (!staging_.empty()) fs::remove_all(staging_, ec);
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
    throw;
  }
}

void OutputDir::CheckReplaceable() const {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) return;
  if (!force_)
    throw InputError(fmt::format("{}: output exists; use --force to overwrite it", shown_));
  if (!fs::is_directory(target_, ec))
    throw InputError(fmt::format("{}: is a file, not a vbi output folder; not replaced", shown_));
  const fs::path cwd = Normalise(fs::current_path());
  if (Within(cwd, target_))
    throw InputError(fmt::format("{}: contains the current folder {}; not replaced (choose a "
                                 "new folder, e.g. --out out/x)",
                                 shown_, cwd.string()));
  if (!IsReplaceableOutput(target_))
    throw InputError(fmt::format("{}: not a vbi output folder (no {} file); not replaced even "
                                 "with --force: remove it yourself or choose another --out",
                                 shown_, kMarker));
}

// Under the lock, every staging or aside folder of this target is a killed run's.
void OutputDir::CleanStale() {
  std::error_code ec;
  const std::string name = target_.filename().string();
  RemoveStalePartials(target_.parent_path(), name);
  const std::string old = "." + name + ".old-";
  std::vector<fs::path> olds;
  for (const auto& e : fs::directory_iterator(target_.parent_path(), ec)) {
    const std::string f = e.path().filename().string();
    bool legacy = false;
    if (f.starts_with(old) && IsOurTail(f.substr(old.size()), &legacy) && !legacy) olds.push_back(e.path());
  }
  // A run killed between "old aside" and "new in": the old output is the one to keep.
  if (!fs::exists(fs::symlink_status(target_, ec)) && !olds.empty()) {
    std::sort(olds.begin(), olds.end(), [](const fs::path& a, const fs::path& b) {
      std::error_code e1, e2;
      return fs::last_write_time(a, e1) > fs::last_write_time(b, e2);
    });
    fs::rename(olds.front(), target_, ec);
    if (!ec) olds.erase(olds.begin());
  }
  for (const auto& p : olds) fs::remove_all(p, ec);
}

OutputDir::~OutputDir() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
  if (lock_fd_ >= 0) {
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
  }
}

fs::path OutputDir::File(const std::string& relative) const {
  fs::path p = staging_ / relative;
  fs::create_directories(p.parent_path());
  return p;
}

std::ofstream OutputDir::Open(const std::string& relative) const {
  std::ofstream out(File(relative));
  if (!out) throw InputError(fmt::format("cannot write {}", (target_ / relative).string()));
  out.precision(10);
  return out;
}

void OutputDir::Commit() {
  std::error_code ec;
  fs::path aside;
  if (fs::exists(fs::symlink_status(target_, ec))) {
    CheckReplaceable();  // appeared while this run computed (not by vbi: we hold the lock)
    aside = target_.parent_path() /
            fmt::format(".{}.old-{}-{}", target_.filename().string(), ::getpid(), Hex());
    fs::rename(target_, aside);
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    if (!aside.empty()) fs::rename(aside, target_);
    throw InputError(fmt::format("{}: cannot move the output into place: {}", shown_, ec.message()));
  }
  committed_ = true;
  if (!aside.empty()) fs::remove_all(aside, ec);  // a failure leaves it for CleanStale
}

// ------------------------------------------------------------------------------ OutputFile

OutputFile::OutputFile(fs::path target, bool force, std::string signature,
                       const std::vector<fs::path>& inputs)
    : shown_(target.string()), signature_(std::move(signature)), force_(force) {
  if (target.empty()) throw InputError("output file: empty path; give a file, e.g. --out out/x.csv");
  target_ = Normalise(target);
  const fs::path given = fs::path(shown_).filename();
  if (target_ == target_.root_path() || given.empty() || given == "." || given == "..")
    throw InputError(fmt::format("{}: names a folder, not a file; give a file, e.g. --out out/x.csv", shown_));
  std::error_code ec;
  for (const auto& in : inputs)
    if (fs::equivalent(in, target_, ec))
      throw InputError(fmt::format("{}: is an input of this command ({}); not overwritten: choose "
                                   "another --out", shown_, in.string()));
  const fs::path parent = target_.parent_path();
  const std::string name = target_.filename().string();
  lock_fd_ = LockTarget(target_, shown_, "output file", &lock_path_);
  try {
    RemoveStalePartials(parent, name);
    existed_ = fs::exists(fs::symlink_status(target_, ec));
    if (existed_) CheckReplaceable();
    staging_ = parent / fmt::format(".{}.partial-{}-{}", name, ::getpid(), Hex());
    const int fd = ::open(staging_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      const std::string why = std::strerror(errno);
      staging_.clear();
      throw InputError(fmt::format("{}: cannot write in {}: {}", shown_, parent.string(), why));
    }
    ::close(fd);
  } catch (...) {
    if (!staging_.empty()) fs::remove(staging_, ec);
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
    throw;
  }
}

OutputFile::~OutputFile() {
  std::error_code ec;
  if (!committed_ && !staging_.empty()) fs::remove(staging_, ec);
  if (lock_fd_ >= 0) {
    ::unlink(lock_path_.c_str());
    ::close(lock_fd_);
  }
}

void OutputFile::CheckReplaceable() const {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target_, ec);
  if (fs::is_directory(st))
    throw InputError(fmt::format("{}: is a folder, not a file; give a file, e.g. --out out/x.csv", shown_));
  if (!fs::is_regular_file(st))
    throw InputError(fmt::format("{}: is not a regular file (a device, link, FIFO or socket); not "
                                 "replaced, even with --force", shown_));
  if (!force_) throw InputError(fmt::format("{}: exists; use --force to overwrite it", shown_));
  std::ifstream in(target_, std::ios::binary);
  std::string head(signature_.size(), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got == 0 && fs::file_size(target_, ec) == 0 && !ec) return;  // empty: nothing to lose
  if (got != signature_.size() || head != signature_)
    throw InputError(fmt::format("{}: not a file this vbi command wrote (it does not begin with "
                                 "\"{}\"); not replaced even with --force: remove it yourself or "
                                 "choose another --out", shown_, signature_));
}

void OutputFile::Write(const std::string& text) const {
  std::ofstream out(staging_, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw InputError(fmt::format("{}: cannot write {}", shown_, staging_.string()));
}

void OutputFile::Commit() {
  std::error_code probe, ec;
  if (existed_ || fs::exists(fs::symlink_status(target_, probe))) {
    CheckReplaceable();  // still (or now) something that may be replaced
    fs::rename(staging_, target_, ec);
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) != 0) {
    // Exclusive creation: a file that appeared meanwhile (not by vbi: we hold the lock) stays.
    if (errno == EEXIST)
      throw InputError(fmt::format("{}: appeared while vbi was writing it; not replaced (the "
                                   "result is not written: run again with another --out)", shown_));
    // File systems without RENAME_NOREPLACE: link() fails if the target exists.
    if (::link(staging_.c_str(), target_.c_str()) != 0)
      ec = std::error_code(errno, std::generic_category());
    else
      fs::remove(staging_);
  }
  if (ec) throw InputError(fmt::format("{}: cannot move the output into place: {}", shown_, ec.message()));
  committed_ = true;
}

}  // namespace vbi
