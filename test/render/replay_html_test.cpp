// The replay page (docs/viewer.md): base64 against RFC 4648's vectors and a decoder of its own, the series'
// JSON, the page's embedded .glb against a ReplayWriter fed the same frames, and rover_sim --replay-html
// against --replay of the same run.

#include "mobmanip/render/replay_html.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mobmanip/render/camera.hpp"
#include "test_scenes.hpp"

namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

namespace {

// base64 decoded by the alphabet's positions (RFC 4648 section 4); throws on a character outside it
std::string decode_base64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned bits = 0;
  int held = 0;
  for (const char c : text) {
    if (c == '=') break;
    const std::size_t v = alphabet.find(c);
    if (v == std::string::npos) throw std::runtime_error(std::string("not base64: '") + c + "'");
    bits = (bits << 6) | static_cast<unsigned>(v);
    held += 6;
    if (held >= 8) {
      held -= 8;
      out += static_cast<char>((bits >> held) & 0xff);
    }
  }
  return out;
}

// the text of the element <script ... id="ID">...</script> of a page, or "" when there is none
std::string script_text(const std::string& page, const std::string& id) {
  const std::size_t tag = page.find("id=\"" + id + "\">");
  if (tag == std::string::npos) return "";
  const std::size_t begin = page.find('>', tag) + 1;
  return page.substr(begin, page.find("</script>", begin) - begin);
}

TEST(ReplayHtml, Base64MatchesTheRfcVectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) EXPECT_EQ(mr::base64(plain), coded) << plain;
}

TEST(ReplayHtml, Base64RoundTripsEveryByteValue) {
  std::string bytes;
  for (int n = 0; n < 3 * 256 + 2; ++n) bytes += static_cast<char>((n * 37 + n / 256) & 0xff);
  for (std::size_t len : {bytes.size(), bytes.size() - 1, bytes.size() - 2}) {
    const std::string coded = mr::base64(bytes.substr(0, len));
    EXPECT_EQ(coded.size(), (len + 2) / 3 * 4);
    EXPECT_EQ(decode_base64(coded), bytes.substr(0, len));
  }
}

TEST(ReplayHtml, SeriesJsonWritesNullForUnknownAndEscapesTags) {
  mr::ReplaySeries s;
  s.title = "a \"b\" </script>";
  s.time = {0.0, 0.5};
  s.pitch = {0.25, std::numeric_limits<double>::quiet_NaN()};
  s.roll = {-0.125, std::numeric_limits<double>::infinity()};
  s.stability_margin = {1.5, 0.75};
  s.rover_bodies = {"base_link", "<x>"};
  const std::string j = mr::replay_series_json(s);
  EXPECT_EQ(j.find('<'), std::string::npos) << j;
  EXPECT_NE(j.find("\"title\":\"a \\\"b\\\" \\u003c/script>\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"time\":[0,0.5]"), std::string::npos) << j;
  EXPECT_NE(j.find("\"pitch\":[0.25,null]"), std::string::npos) << j;
  EXPECT_NE(j.find("\"roll\":[-0.125,null]"), std::string::npos) << j;
  EXPECT_NE(j.find("\"stability_margin\":[1.5,0.75]"), std::string::npos) << j;
  EXPECT_NE(j.find("\"rover_bodies\":[\"base_link\",\"\\u003cx>\"]"), std::string::npos) << j;
}

TEST(ReplayHtml, ViewerScriptThatWouldEndItsElementIsRefused) {
  EXPECT_THROW(mr::replay_html("glb", mr::ReplaySeries{}, "var s = '</script>';"), std::invalid_argument);
  EXPECT_NO_THROW(mr::replay_html("glb", mr::ReplaySeries{}, "var s = '<\\/script>';"));
}

// The page's .glb is the one a ReplayWriter writes for the same frames; --replay's callback gets the same
// bytes; one series entry per key (a frame the replay drops has none); the start view is the chase camera's
TEST(ReplayHtml, WriterEmbedsTheReplaysGlbAndOneEntryPerKey) {
  std::string plain_glb, page, glb_too;
  mr::ReplayWriter plain([&](const std::string& b) { plain_glb = b; });
  mr::ReplayHtmlWriter html(
      "/* viewer */", "box.world", 25.0, [&](const std::string& b) { page = b; },
      [&](const std::string& b) { glb_too = b; });
  ms::SceneDescription scene = mr::testing::box_scene(true);
  scene.rover_bodies = 1;
  plain.begin(scene);
  html.begin(scene);
  const double times[] = {0.0, 0.04, 0.04, 0.08};  // the repeated time is dropped
  for (int k = 0; k < 4; ++k) {
    ms::ScenePoses p = mr::testing::box_poses(times[k]);
    p.pitch = 0.01 * k;
    p.roll = -0.02 * k;
    p.stability_margin = 0.5 + k;
    plain.frame(p);
    html.frame(p);
  }
  EXPECT_EQ(plain.end(), 3);
  EXPECT_EQ(html.end(), 3);
  ASSERT_FALSE(plain_glb.empty());
  EXPECT_EQ(glb_too, plain_glb);
  EXPECT_EQ(decode_base64(script_text(page, "mobmanip-glb")), plain_glb);
  const std::string json = script_text(page, "mobmanip-run");
  EXPECT_NE(json.find("\"time\":[0,0.04,0.08]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"pitch\":[0,0.01,0.03]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"stability_margin\":[0.5,1.5,3.5]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"rover_bodies\":[\"chassis\"]"), std::string::npos) << json;
  EXPECT_NE(page.find("<script>\n/* viewer */\n</script>"), std::string::npos);

  mr::CameraRig rig;  // chase, at the first key
  const mr::CameraView view = rig.update(mr::testing::box_poses(0.0));
  EXPECT_DOUBLE_EQ(html.series().eye.x(), view.eye.x());
  EXPECT_DOUBLE_EQ(html.series().eye.z(), view.eye.z());
  EXPECT_DOUBLE_EQ(html.series().target.x(), view.target.x());
  EXPECT_DOUBLE_EQ(html.series().fov_deg, 50.0);
  EXPECT_LT(html.series().eye.x(), html.series().target.x());  // behind the box, looking along +x
}

TEST(ReplayHtml, PageIsWrittenEvenWhenTheGlbWriteFails) {
  std::string page;
  mr::ReplayHtmlWriter html(
      "", "t", 30.0, [&](const std::string& b) { page = b; },
      [](const std::string&) { throw std::runtime_error("disk full"); });
  html.begin(mr::testing::box_scene());
  html.frame(mr::testing::box_poses(0.0));
  EXPECT_THROW(html.end(), std::runtime_error);
  EXPECT_NE(page.find("</html>"), std::string::npos);
  EXPECT_EQ(html.end(), 1);  // once only
}

// ---- rover_sim --replay-html ----

struct Cli {
  int status = -1;
  std::string err;
};

std::string temp_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mobmanip_replay_html_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

Cli rover_sim(const std::string& args) {
  const std::string err = temp_path("err.txt");
  const int st = std::system((std::string(ROVER_SIM_EXE) + " " + args + " >/dev/null 2>" + err).c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}

void expect_exit_2_naming(const Cli& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
}

const std::string kRun = "--quiet --world rocks --duration 1.5 --seed 3 --summary /dev/null ";

#if MOBMANIP_TEST_HAVE_WEB_VIEWER
std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The page's .glb is byte for byte what --replay writes: in the same run, and in another run of the same
// world and seed (--replay alone)
TEST(RoverSimReplayHtml, PageEmbedsTheGlbOfReplay) {
  const std::string page = temp_path("both/run.html"), glb = temp_path("both/run.glb"), alone = temp_path("alone.glb");
  ASSERT_EQ(rover_sim(kRun + "--replay-html " + page + " --replay " + glb).status, 0);
  ASSERT_EQ(rover_sim(kRun + "--replay " + alone).status, 0);
  const std::string html = read(page), bytes = read(alone);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(read(glb), bytes);
  EXPECT_EQ(decode_base64(script_text(html, "mobmanip-glb")), bytes);
  const std::string json = script_text(html, "mobmanip-run");
  EXPECT_EQ(json.rfind("{\"title\":\"rocks.world\",\"fps\":30,\"time\":[0,0.033,", 0), 0u) << json.substr(0, 80);
  EXPECT_NE(html.find("replayReady"), std::string::npos);  // the viewer script is inlined
  EXPECT_FALSE(std::filesystem::exists(page + ".part"));
  // the page alone: the same .glb again (same seed, same bytes)
  const std::string only = temp_path("only.html");
  ASSERT_EQ(rover_sim(kRun + "--replay-html " + only).status, 0);
  EXPECT_EQ(decode_base64(script_text(read(only), "mobmanip-glb")), bytes);
}

TEST(RoverSimReplayHtml, BadPathIsExit2BeforeTheRunAndAnInterruptedRunWritesThePage) {
  const std::string plain = temp_path("plain.txt");
  std::ofstream(plain) << "a file, not a folder";
  expect_exit_2_naming(rover_sim(kRun + "--replay-html " + plain + "/run.html"), "option --replay-html");
  expect_exit_2_naming(rover_sim(kRun + "--replay-html ''"), "option --replay-html: needs a file name");

  const std::string page = temp_path("interrupted.html");
  const std::string cmd = "sh -c '" + std::string(ROVER_SIM_EXE) +
                          " --quiet --world flat --duration 100000 --summary /dev/null --replay-html " + page +
                          " & pid=$!; sleep 1; kill -INT $pid; wait $pid; exit $?'";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 128 + SIGINT);
  const std::string html = read(page);
  ASSERT_GT(html.size(), 100u);
  EXPECT_EQ(html.substr(html.size() - 8), "</html>\n");
  EXPECT_EQ(decode_base64(script_text(html, "mobmanip-glb")).substr(0, 4), "glTF");
  EXPECT_FALSE(std::filesystem::exists(page + ".part"));
}
#else
TEST(RoverSimReplayHtml, WithoutTheWebViewerTheOptionIsExit2) {
  expect_exit_2_naming(rover_sim(kRun + "--replay-html " + temp_path("x.html")), "without the web viewer");
  EXPECT_FALSE(std::filesystem::exists(temp_path("x.html")));
}
#endif

}  // namespace
