// The ffmpeg pipe: raw rgb24 frames on stdin, H.264 out.
#include "mobmanip/render/video_writer.hpp"

#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

namespace mobmanip::render {
namespace {

// 'it'"'"'s' style quoting for /bin/sh
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

// Writes with SIGPIPE blocked on this thread, so a dead ffmpeg shows up as EPIPE, not as a killed process;
// a SIGPIPE raised meanwhile is consumed before the mask is restored.
bool write_all_no_sigpipe(std::FILE* pipe, const std::uint8_t* data, std::size_t bytes) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  const bool ok = std::fwrite(data, 1, bytes, pipe) == bytes && std::fflush(pipe) == 0;
  if (!ok) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

}  // namespace

std::string find_on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0 ? program : std::string();
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  const std::string all(path);
  std::size_t start = 0;
  while (start <= all.size()) {
    const std::size_t end = std::min(all.find(':', start), all.size());
    const std::string dir = end > start ? all.substr(start, end - start) : std::string(".");
    const std::string candidate = dir + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

VideoWriter::~VideoWriter() {
  close();
}

RenderStatus VideoWriter::open(const std::string& path, int width, int height, double fps) {
  close();
  width_ = width;
  height_ = height;
  frames_ = 0;
  failed_ = false;
  path_ = path;
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    message_ = "ffmpeg not found on PATH: video " + path + " not written (PNG frames, if requested, still are)";
    return RenderStatus::kFfmpegNotFound;
  }
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0 || !(fps > 0.0)) {
    message_ = "video " + path + ": width and height must be even and positive, fps positive";
    return RenderStatus::kBadInput;
  }
  char geometry[64];
  std::snprintf(geometry, sizeof geometry, "-s %dx%d -r %.6g", width, height, fps);
  const std::string command = shell_quote(ffmpeg) + " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 " +
                              geometry + " -i - -an -c:v libx264 -preset veryfast -crf 20 -pix_fmt yuv420p " +
                              "-movflags +faststart " + shell_quote(path);
  pipe_ = popen(command.c_str(), "w");
  if (pipe_ == nullptr) {
    message_ = "could not start ffmpeg for " + path + ": " + std::strerror(errno);
    return RenderStatus::kVideoPipeFailed;
  }
  return RenderStatus::kOk;
}

RenderStatus VideoWriter::write(const std::uint8_t* rgb) {
  if (pipe_ == nullptr || failed_) return RenderStatus::kVideoPipeFailed;
  const std::size_t bytes = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3u;
  if (!write_all_no_sigpipe(pipe_, rgb, bytes)) {
    failed_ = true;
    message_ =
        "ffmpeg stopped reading frames for " + path_ + " (broken pipe after " + std::to_string(frames_) + " frames)";
    return RenderStatus::kVideoPipeFailed;
  }
  ++frames_;
  return RenderStatus::kOk;
}

RenderStatus VideoWriter::close() {
  if (pipe_ == nullptr) return RenderStatus::kOk;
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  const int status = pclose(pipe_);
  const timespec zero{0, 0};
  sigtimedwait(&pipe_set, nullptr, &zero);
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  pipe_ = nullptr;
  if (failed_) return RenderStatus::kVideoPipeFailed;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    message_ = "ffmpeg failed writing " + path_ + " (exit status " +
               std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
    return RenderStatus::kVideoPipeFailed;
  }
  return RenderStatus::kOk;
}

}  // namespace mobmanip::render
