#pragma once
/// \file
/// \brief Status codes of the renderer, the image and video writers and the frame sink.

namespace mobmanip::render {

/// What happened; every non-kOk value comes with a message naming the file, command or GL call.
enum class RenderStatus {
  kOk,
  kContextFailed,    ///< no GL context (OSMesa missing, or too old for GL 3.3)
  kGlError,          ///< a shader did not compile or a framebuffer is incomplete
  kBadInput,         ///< an invalid option or scene (zero size, index out of range)
  kIoError,          ///< a directory or PNG file could not be created, written or read
  kFfmpegNotFound,   ///< no `ffmpeg` on PATH: the video is skipped, PNG frames are still written
  kVideoPipeFailed,  ///< ffmpeg started but failed (broken pipe or non-zero exit)
  kNotStarted,       ///< frame() before a successful begin()
};

/// The name of a status, e.g. "ffmpeg_not_found".
inline const char* to_string(RenderStatus s) {
  switch (s) {
    case RenderStatus::kOk: return "ok";
    case RenderStatus::kContextFailed: return "context_failed";
    case RenderStatus::kGlError: return "gl_error";
    case RenderStatus::kBadInput: return "bad_input";
    case RenderStatus::kIoError: return "io_error";
    case RenderStatus::kFfmpegNotFound: return "ffmpeg_not_found";
    case RenderStatus::kVideoPipeFailed: return "video_pipe_failed";
    case RenderStatus::kNotStarted: return "not_started";
  }
  return "unknown";
}

}  // namespace mobmanip::render
