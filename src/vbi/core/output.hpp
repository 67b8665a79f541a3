// output.hpp — an output folder or file that appears whole or not at all, and never costs data.
//
// Files are written into a hidden staging folder beside the target (".NAME.partial-PID-X");
// Commit() puts it in place. If the run fails (exception, destructor without Commit), the
// staging folder is removed: no half-written output is left behind.
//
// Safety rules (docs/architecture.md, "Output folders"):
// - The target is normalised first (`DIR/`, `.`, `a/../b`, symlinked parents), so the staging
//   folder is always a sibling of the target, never inside it.
// - Exclusive: a lock file ".NAME.lock" beside the target (flock, holding the PID) is held from
//   construction to destruction; a second vbi process writing the same target fails at once
//   with an InputError naming the PID, instead of silently replacing the first one's output.
// - An existing target is an error unless `force`; with `force` it is replaced only if it is
//   a vbi output (holds the marker file kMarker, written into every output; outputs of older
//   vbi versions are recognised by their files), an empty folder, and does not contain the
//   current working directory.
// - Atomic replacement: the old folder is renamed aside (".NAME.old-PID-X"), the new one is
//   renamed in, then the old one is deleted. A process killed between the two renames leaves
//   the old output aside; the next OutputDir for that target renames it back.
// - Stale staging and aside folders of killed runs for the same target are removed (they can
//   only be stale: their writer would hold the lock).
// - A target that cannot be created (under a file, /dev/null/x, /proc/x, no permission) is
//   an InputError naming the folder and the reason.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace vbi {

class OutputDir {
 public:
  /// Name of the marker file written into every output folder.
  static constexpr const char* kMarker = ".vbi-output";

  /// Throws InputError if `target` is empty, cannot be created, is locked by another process,
  /// or exists and is not replaceable (no `force`, not a vbi output, holds the working folder).
  OutputDir(std::filesystem::path target, bool force);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  /// Path of a file inside the staging folder (creates sub-folders as needed).
  std::filesystem::path File(const std::string& relative) const;
  /// Opens a file for writing inside the staging folder; throws on failure.
  std::ofstream Open(const std::string& relative) const;
  /// Moves the staging folder onto the target (atomically replacing it when forced).
  void Commit();
  /// The normalised absolute target.
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }

 private:
  void CleanStale();
  void CheckReplaceable() const;

  std::string shown_;  ///< the target as the user wrote it (messages)
  std::filesystem::path target_, staging_, lock_path_;
  bool force_ = false;
  bool committed_ = false;
  int lock_fd_ = -1;
};

/// A single output file under the same rules as an output folder (docs/architecture.md,
/// "Output files"): the text is written to a unique staging file ".NAME.partial-PID-X" beside
/// the target (created exclusively), and Commit() renames it onto the target.
/// - Exclusive: the lock ".NAME.lock" beside the target is held from construction to
///   destruction; a second vbi process writing the same file fails at once (InputError).
/// - A new target is created exclusively: if something appeared at the path meanwhile, Commit()
///   refuses instead of replacing it.
/// - An existing target is an error unless `force`; with `force` it is replaced only if it is a
///   regular file that vbi wrote: it begins with `signature` (the command's first line), or is
///   empty. A folder, a device, a symbolic link, a FIFO, or a file of other content is refused.
/// - Never an input: a target that is the same file as one of `inputs` is refused.
/// - On failure (exception, destruction without Commit) the staging file is removed; staging
///   files of killed runs for the same target are removed under the lock.
class OutputFile {
 public:
  OutputFile(std::filesystem::path target, bool force, std::string signature,
             const std::vector<std::filesystem::path>& inputs = {});
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Writes `text` into the staging file (replacing what was written before); throws on failure.
  void Write(const std::string& text) const;
  /// Renames the staging file onto the target.
  void Commit();
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }

 private:
  void CheckReplaceable() const;

  std::string shown_, signature_;
  std::filesystem::path target_, staging_, lock_path_;
  bool force_ = false, existed_ = false, committed_ = false;
  int lock_fd_ = -1;
};

/// True if `dir` is a folder vbi may replace: it holds OutputDir::kMarker, or the files of an
/// output of an older vbi version (report.md and model/, modes.csv and mode_shapes.csv,
/// diagnosis.json), or nothing.
bool IsReplaceableOutput(const std::filesystem::path& dir);

}  // namespace vbi
