#pragma once
/// \file
/// \brief An output file that is complete or absent: written under a temporary name beside its path and
/// renamed onto it when committed, with every write and the close checked.
///
/// `rover_sim`'s outputs (summary JSON, telemetry CSV) go through it, so a run killed half-way never
/// leaves a torn file at the path and never wipes the previous one; a full disk or a closed pipe is an
/// error naming the file instead of silence. Paths that exist and are not regular files (`/dev/stdout`, a
/// FIFO, a device) are written in place: there is nothing to rename onto them.

#include <cstddef>
#include <cstdio>
#include <functional>
#include <string>

namespace mobmanip::sim {

class OutputFile {
 public:
  /// No file: every call is a no-op.
  OutputFile() = default;
  /// \brief Opens `path` for writing, creating missing parent folders.
  /// \param option Names the output in messages ("--telemetry").
  /// \throws InputError when a parent folder cannot be created or the file cannot be opened (before any
  ///         data is written: the CLI reports it as bad input).
  OutputFile(const std::string& path, const std::string& option);
  /// Closes the file without committing it: the temporary file is removed, the path is untouched (only a
  /// process killed outright leaves `PATH.part` behind).
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  bool is_open() const { return f_ != nullptr; }
  /// The path being written (the temporary one until commit()).
  const std::string& writing_path() const { return writing_; }

  /// Appends `n` bytes (buffered). \throws OutputError naming the file when the system refuses them.
  void write(const char* data, std::size_t n);
  void write(const std::string& text) { write(text.data(), text.size()); }
  /// Flushes the buffer to the system. \throws OutputError on failure.
  void flush();
  /// \brief Flushes, closes and renames the temporary file onto the path. Idempotent.
  /// \throws OutputError when a write, the close or the rename fails (the temporary file is removed).
  void commit();

  /// The temporary name used for `path`: `path` + ".part" (what a reader of a folder skips).
  static std::string temporary_path(const std::string& path);

 private:
  [[noreturn]] void fail(const std::string& what, int err);
  std::FILE* f_ = nullptr;
  std::string path_, writing_, option_;
  bool in_place_ = false;
};

/// \brief A writer of one whole file at once (a replay, written at the end of a run, also one that failed
/// midway): it writes `bytes` into `file` and commits it. `file` must outlive the writer.
std::function<void(const std::string& bytes)> commit_whole(OutputFile& file);

/// \brief Makes sure `dir` is a folder files can be written in: creates it (and its parents) when missing,
/// then creates and removes a probe file in it.
/// \throws InputError "option OPTION: ..." naming the folder and the reason (under a regular file, in /proc,
///         read-only).
void prepare_output_folder(const std::string& dir, const std::string& option);

/// \brief Makes sure the parent folder of the file `path` exists (creating it) and is writable.
/// \throws InputError as prepare_output_folder() does.
void prepare_output_parent(const std::string& path, const std::string& option);

}  // namespace mobmanip::sim
