// Complete-or-absent output files: a temporary name, checked writes, rename on commit.

#include "mobmanip/sim/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "mobmanip/sim/error.hpp"

namespace mobmanip::sim {
namespace {

namespace fs = std::filesystem;

std::string reason(int err) {
  return err ? std::strerror(err) : "unknown error";
}

}  // namespace

std::string OutputFile::temporary_path(const std::string& path) {
  return path + ".part";
}

OutputFile::OutputFile(const std::string& path, const std::string& option) : path_(path), option_(option) {
  if (path.empty()) return;
  std::error_code ec;
  const fs::path p(path);
  const fs::file_status st = fs::status(p, ec);
  in_place_ = fs::exists(st) && !fs::is_regular_file(st);
  if (fs::is_directory(st)) throw InputError("option " + option + ": '" + path + "' is a folder");
  if (!in_place_) prepare_output_parent(path, option);
  writing_ = in_place_ ? path : temporary_path(path);
  errno = 0;
  f_ = std::fopen(writing_.c_str(), "wb");
  if (!f_) throw InputError("option " + option + ": cannot write '" + writing_ + "': " + reason(errno));
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 16);
}

OutputFile::~OutputFile() {
  if (!f_) return;
  std::fclose(f_);
  std::error_code ec;
  if (!in_place_) fs::remove(writing_, ec);  // never committed: absent, not torn
}

void OutputFile::fail(const std::string& what, int err) {
  if (f_) std::fclose(f_);
  f_ = nullptr;
  if (!in_place_) {
    std::error_code ec;
    fs::remove(writing_, ec);
  }
  throw OutputError(path_ + ": " + what + ": " + reason(err) + " (" + option_ + ")");
}

void OutputFile::write(const char* data, std::size_t n) {
  if (!f_) return;
  errno = 0;
  if (std::fwrite(data, 1, n, f_) != n || std::ferror(f_)) fail("write failed", errno);
}

void OutputFile::flush() {
  if (!f_) return;
  errno = 0;
  if (std::fflush(f_) != 0) fail("write failed", errno);
}

void OutputFile::commit() {
  if (!f_) return;
  errno = 0;
  if (std::fflush(f_) != 0 || std::ferror(f_)) fail("write failed", errno);
  std::FILE* f = f_;
  f_ = nullptr;
  errno = 0;
  if (std::fclose(f) != 0) fail("close failed", errno);
  if (in_place_) return;
  std::error_code ec;
  fs::rename(writing_, path_, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(writing_, ignored);
    throw OutputError(path_ + ": cannot rename '" + writing_ + "' onto it: " + ec.message() + " (" + option_ + ")");
  }
}

void prepare_output_folder(const std::string& dir, const std::string& option) {
  if (dir.empty()) return;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir, ec))
      throw InputError("option " + option + ": cannot create the folder '" + dir +
                       "': " + (ec ? ec.message() : std::string("a file of that name is in the way")));
  }
  const fs::path probe = fs::path(dir) / ".mobmanip-write-test";
  errno = 0;
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) throw InputError("option " + option + ": cannot write in the folder '" + dir + "': " + reason(errno));
  std::fclose(f);
  fs::remove(probe, ec);
}

void prepare_output_parent(const std::string& path, const std::string& option) {
  const fs::path parent = fs::path(path).parent_path();
  prepare_output_folder(parent.empty() ? std::string(".") : parent.string(), option);
}

std::function<void(const std::string& bytes)> commit_whole(OutputFile& file) {
  return [&file](const std::string& bytes) {
    file.write(bytes);
    file.commit();
  };
}

}  // namespace mobmanip::sim
