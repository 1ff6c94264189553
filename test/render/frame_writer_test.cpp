#include "mobmanip/render/frame_writer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "mobmanip/render/png_io.hpp"
#include "test_scenes.hpp"

namespace fs = std::filesystem;
namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

namespace {

using mr::testing::box_scene;
ms::ScenePoses poses_at(double t) {
  return mr::testing::box_poses(t);
}

mr::FrameWriterOptions small(const fs::path& dir) {
  mr::FrameWriterOptions o;
  o.render.width = 64;
  o.render.height = 48;
  o.render.shadow_map_size = 256;
  o.fps = 10.0;
  o.frames_dir = (dir / "frames").string();
  return o;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Sets PATH for the lifetime of the object.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& value) {
    const char* old = std::getenv("PATH");
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv("PATH", value.c_str(), 1);
  }
  ~ScopedPath() {
    if (had_) {
      setenv("PATH", old_.c_str(), 1);
    } else {
      unsetenv("PATH");
    }
  }

 private:
  bool had_ = false;
  std::string old_;
};

TEST(FrameWriter, WritesNumberedPngsAtTheFrameRate) {
  const fs::path dir = fresh_dir("mobmanip_frames_test");
  mr::FrameWriter sink(small(dir));
  ASSERT_EQ(sink.begin(box_scene()), mr::RenderStatus::kOk) << sink.message();
  // 1 s of simulation at 100 Hz, frames at 10 Hz
  for (int step = 0; step <= 100; ++step) {
    const double t = step * 0.01;
    if (sink.frame_due(t)) {
      ASSERT_EQ(sink.frame(poses_at(t)), mr::RenderStatus::kOk) << sink.message();
    }
  }
  EXPECT_EQ(sink.finish(), 11);
  EXPECT_EQ(sink.finish(), 11);  // idempotent
  for (int i = 0; i < 11; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", i);
    EXPECT_TRUE(fs::exists(dir / "frames" / name)) << name;
  }
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_000011.png"));
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  std::string error;
  ASSERT_EQ(mr::read_png((dir / "frames" / "frame_000010.png").string(), &w, &h, &rgb, &error), mr::RenderStatus::kOk);
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 48);
  fs::remove_all(dir);
}

TEST(FrameWriter, MissingFfmpegIsAClearNonFatalError) {
  const fs::path dir = fresh_dir("mobmanip_no_ffmpeg_test");
  fs::create_directories(dir / "empty_bin");
  auto options = small(dir);
  options.video_path = (dir / "run.mp4").string();
  ScopedPath path((dir / "empty_bin").string());
  mr::FrameWriter sink(options);
  const mr::RenderStatus s = sink.begin(box_scene());
  EXPECT_EQ(s, mr::RenderStatus::kFfmpegNotFound);
  EXPECT_FALSE(mr::is_fatal(s));
  EXPECT_NE(sink.message().find("ffmpeg not found"), std::string::npos) << sink.message();
  EXPECT_TRUE(sink.active());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sink.frame(poses_at(0.1 * i)), mr::RenderStatus::kOk);
  EXPECT_EQ(sink.finish(), 3);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000002.png"));
  EXPECT_FALSE(fs::exists(dir / "run.mp4"));
  fs::remove_all(dir);
}

TEST(FrameWriter, VideoOnlyWithoutFfmpegWritesNothing) {
  const fs::path dir = fresh_dir("mobmanip_no_ffmpeg_video_only");
  fs::create_directories(dir / "empty_bin");
  auto options = small(dir);
  options.frames_dir.clear();
  options.video_path = (dir / "run.mp4").string();
  ScopedPath path((dir / "empty_bin").string());
  mr::FrameWriter sink(options);
  EXPECT_EQ(sink.begin(box_scene()), mr::RenderStatus::kFfmpegNotFound);
  EXPECT_FALSE(sink.active());
  EXPECT_FALSE(sink.frame_due(0.0));
  EXPECT_EQ(sink.frame(poses_at(0.0)), mr::RenderStatus::kNotStarted);
  EXPECT_EQ(sink.finish(), 0);
  fs::remove_all(dir);
}

TEST(FrameWriter, EncodesAVideoWhenFfmpegIsInstalled) {
  if (mr::find_on_path("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = fresh_dir("mobmanip_video_test");
  auto options = small(dir);
  options.frames_dir.clear();
  options.video_path = (dir / "run.mp4").string();
  mr::FrameWriter sink(options);
  ASSERT_EQ(sink.begin(box_scene()), mr::RenderStatus::kOk) << sink.message();
  for (int i = 0; i < 12; ++i) ASSERT_EQ(sink.frame(poses_at(0.1 * i)), mr::RenderStatus::kOk) << sink.message();
  EXPECT_EQ(sink.finish(), 12);
  ASSERT_TRUE(fs::exists(dir / "run.mp4"));
  EXPECT_GT(fs::file_size(dir / "run.mp4"), 200u);
  fs::remove_all(dir);
}

TEST(FrameWriter, WriteErrorsAreReportedAndCounted) {
  const fs::path dir = fresh_dir("mobmanip_write_error_test");
  mr::FrameWriter sink(small(dir));
  ASSERT_EQ(sink.begin(box_scene()), mr::RenderStatus::kOk) << sink.message();
  fs::remove_all(dir / "frames");  // the PNGs can no longer be written
  // the error comes back from a later frame() or from finish(), depending on the writer thread's timing
  for (int i = 0; i < 4; ++i) sink.frame(poses_at(0.1 * i));
  EXPECT_EQ(sink.finish(), 0);
  EXPECT_NE(sink.message().find("frame_0000"), std::string::npos) << sink.message();
  fs::remove_all(dir);
}

TEST(FrameWriter, FailingFfmpegDoesNotStopThePngs) {
  if (mr::find_on_path("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path dir = fresh_dir("mobmanip_ffmpeg_fails_test");
  auto options = small(dir);
  options.video_path = (dir / "no" / "such" / "dir" / "run.mp4").string();  // ffmpeg cannot open it
  mr::FrameWriter sink(options);
  ASSERT_EQ(sink.begin(box_scene()), mr::RenderStatus::kOk) << sink.message();
  for (int i = 0; i < 6; ++i) sink.frame(poses_at(0.1 * i));
  EXPECT_EQ(sink.finish(), 6);
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_000005.png"));
  EXPECT_NE(sink.message().find("ffmpeg"), std::string::npos) << sink.message();
  fs::remove_all(dir);
}

TEST(FrameWriter, OddSizeVideoIsBadInput) {
  mr::FrameWriterOptions options;
  options.video_path = "/tmp/mobmanip_odd.mp4";
  options.render.width = 63;
  options.render.height = 48;
  mr::FrameWriter sink(options);
  const mr::RenderStatus s = sink.begin(box_scene());
  EXPECT_EQ(s, mr::RenderStatus::kBadInput);
  EXPECT_TRUE(mr::is_fatal(s));
  EXPECT_NE(sink.message().find("even"), std::string::npos) << sink.message();
}

TEST(FrameWriter, NothingRequestedIsANoOp) {
  mr::FrameWriterOptions options;
  mr::FrameWriter sink(options);
  EXPECT_EQ(sink.begin(box_scene()), mr::RenderStatus::kOk);
  EXPECT_FALSE(sink.active());
  EXPECT_EQ(sink.finish(), 0);
}

TEST(FrameWriter, UnwritableFramesDirIsFatal) {
  mr::FrameWriterOptions options;
  options.frames_dir = "/proc/mobmanip-cannot-create";
  mr::FrameWriter sink(options);
  const mr::RenderStatus s = sink.begin(box_scene());
  EXPECT_EQ(s, mr::RenderStatus::kIoError);
  EXPECT_TRUE(mr::is_fatal(s));
  EXPECT_NE(sink.message().find("/proc/mobmanip-cannot-create"), std::string::npos);
}

}  // namespace
