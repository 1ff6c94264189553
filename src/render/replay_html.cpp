// A run as one web page: the replay's .glb in base64, the run's series as JSON, the bundled viewer script.

#include "mobmanip/render/replay_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <utility>

#include "mobmanip/render/camera.hpp"

namespace mobmanip::render {
namespace {

void append_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x);
  out += text;
}

void append_numbers(std::string& out, const std::vector<double>& xs) {
  out += '[';
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (i) out += ',';
    append_number(out, xs[i]);
  }
  out += ']';
}

void append_vector(std::string& out, const Eigen::Vector3d& v) {
  append_numbers(out, {v.x(), v.y(), v.z()});
}

// a JSON string; '<' escaped so that the text cannot end the script element holding it
void append_string(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || c == '<') {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", u);
      out += esc;
    } else {
      out += c;
    }
  }
  out += '"';
}

std::string page_title(const std::string& title) {
  std::string out;
  for (const char c : title) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16 | static_cast<unsigned char>(bytes[i + 1]) << 8 |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += kAlphabet[v >> 6 & 63];
    out += kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += rest == 2 ? kAlphabet[v >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string replay_series_json(const ReplaySeries& s) {
  std::string out = "{\"title\":";
  append_string(out, s.title);
  out += ",\"fps\":";
  append_number(out, s.fps);
  const std::pair<const char*, const std::vector<double>*> series[] = {
      {"time", &s.time}, {"pitch", &s.pitch}, {"roll", &s.roll}, {"stability_margin", &s.stability_margin}};
  for (const auto& [name, values] : series) {
    out += ",\"";
    out += name;
    out += "\":";
    append_numbers(out, *values);
  }
  out += ",\"start_view\":{\"eye\":";
  append_vector(out, s.eye);
  out += ",\"target\":";
  append_vector(out, s.target);
  out += ",\"fov\":";
  append_number(out, s.fov_deg);
  out += "},\"sun_direction\":";
  append_vector(out, s.sun_direction);
  out += ",\"rover_bodies\":[";
  for (std::size_t i = 0; i < s.rover_bodies.size(); ++i) {
    if (i) out += ',';
    append_string(out, s.rover_bodies[i]);
  }
  out += "]}";
  return out;
}

std::string replay_html(const std::string& glb, const ReplaySeries& series, const std::string& viewer_js) {
  if (viewer_js.find("</script") != std::string::npos)
    throw std::invalid_argument("the viewer script contains \"</script\": it cannot be inlined");
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<link rel=\"icon\" href=\"data:,\">\n<title>mobmanip replay: " +
      page_title(series.title) + "</title>\n</head>\n<body>\n<script type=\"application/json\" id=\"mobmanip-run\">";
  out += replay_series_json(series);
  out += "</script>\n<script type=\"application/octet-stream\" id=\"mobmanip-glb\">";
  out += base64(glb);
  out += "</script>\n<script>\n";
  out += viewer_js;
  out += "\n</script>\n</body>\n</html>\n";
  return out;
}

ReplayHtmlWriter::ReplayHtmlWriter(std::string viewer_js, std::string title, double fps, Write write_html,
                                   Write write_glb)
    : replay_([](const std::string&) {}),
      viewer_js_(std::move(viewer_js)),
      write_html_(std::move(write_html)),
      write_glb_(std::move(write_glb)) {
  series_.title = std::move(title);
  series_.fps = fps;
}

void ReplayHtmlWriter::begin(const sim::SceneDescription& scene) {
  replay_.begin(scene);
  begun_ = true;
  written_ = false;
  const std::string title = series_.title;
  const double fps = series_.fps;
  series_ = ReplaySeries{};
  series_.title = title;
  series_.fps = fps;
  series_.sun_direction = scene.sun_direction;
  const auto n = std::min(scene.body_names.size(), static_cast<std::size_t>(std::max(scene.rover_bodies, 0)));
  series_.rover_bodies.assign(scene.body_names.begin(), scene.body_names.begin() + static_cast<std::ptrdiff_t>(n));
}

void ReplayHtmlWriter::frame(const sim::ScenePoses& poses) {
  const int before = replay_.frames();
  replay_.frame(poses);
  if (replay_.frames() == before) return;  // dropped by the replay: no key, no entry
  if (series_.time.empty()) {              // the start view: the renderer's chase camera at the first key
    CameraRig rig;
    const CameraView view = rig.update(poses);
    series_.eye = view.eye;
    series_.target = view.target;
    series_.fov_deg = rig.options().fov_y_deg;
  }
  series_.time.push_back(poses.time);
  series_.pitch.push_back(poses.pitch);
  series_.roll.push_back(poses.roll);
  series_.stability_margin.push_back(poses.stability_margin);
}

int ReplayHtmlWriter::end() {
  if (begun_ && !written_) {
    written_ = true;
    const std::string glb = replay_.glb();
    std::exception_ptr first;
    for (const Write* w : {&write_glb_, &write_html_}) {
      if (!*w) continue;
      try {
        (*w)(w == &write_glb_ ? glb : replay_html(glb, series_, viewer_js_));
      } catch (...) {
        if (!first) first = std::current_exception();
      }
    }
    if (first) std::rethrow_exception(first);
  }
  return replay_.frames();
}

std::string ReplayHtmlWriter::html() const {
  return replay_html(replay_.glb(), series_, viewer_js_);
}

}  // namespace mobmanip::render
