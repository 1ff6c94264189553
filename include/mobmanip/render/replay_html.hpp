#pragma once
/// \file
/// \brief A run as one self-contained web page (rover_sim --replay-html, docs/viewer.md): the replay's .glb
/// (ReplayWriter) in base64, the run's series as JSON and the bundled viewer script, in one HTML file.
///
/// The page's data elements: `<script type="application/json" id="mobmanip-run">` holds
/// `{"title", "fps", "time": [s], "pitch": [rad], "roll": [rad], "stability_margin": [rad],
/// "start_view": {"eye": [m], "target": [m], "fov": deg}, "sun_direction": [...], "rover_bodies": [names]}`
/// (simulator coordinates; a value not known is null), one entry per key of the replay's animation;
/// `<script type="application/octet-stream" id="mobmanip-glb">` holds the .glb in base64. The viewer
/// script (web/src/ bundled with three.js) reads both.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mobmanip/render/replay_writer.hpp"
#include "mobmanip/sim/run.hpp"

namespace mobmanip::render {

/// What the page shows besides the scene: one entry per replay key.
struct ReplaySeries {
  std::string title;                                                       ///< the page's title (the world's name)
  double fps = 30.0;                                                       ///< keys per simulated second asked for
  std::vector<double> time, pitch, roll, stability_margin;                 ///< s, rad (NaN: unknown)
  Eigen::Vector3d eye{-4.0, -4.0, 3.0}, target = Eigen::Vector3d::Zero();  ///< start view, m, world
  double fov_deg = 50.0;                                                   ///< vertical
  Eigen::Vector3d sun_direction{-0.4, -0.3, -1.0};  ///< the scene's (direction the light travels)
  std::vector<std::string> rover_bodies;            ///< the rover's body nodes (silhouette mode)
};

/// RFC 4648 base64 of `bytes` (with '=' padding, no line breaks).
std::string base64(const std::string& bytes);

/// The series as the page's JSON (numbers with 9 significant digits, NaN as null, '<' escaped in strings).
std::string replay_series_json(const ReplaySeries& series);

/// \brief The page: `glb` in base64, the series' JSON and `viewer_js` (the bundled viewer) inlined.
/// \throws std::invalid_argument when `viewer_js` contains "</script" (it would end its element early).
std::string replay_html(const std::string& glb, const ReplaySeries& series, const std::string& viewer_js);

/// \brief A FrameSink that collects the run as a ReplayWriter does, with the series, and writes the page at
/// end(). The .glb is built once: `write_glb`, when given, receives the same bytes the page embeds
/// (rover_sim --replay and --replay-html together).
class ReplayHtmlWriter : public sim::FrameSink {
 public:
  using Write = ReplayWriter::Write;

  /// \param viewer_js The bundled viewer script (share/mobmanip/web/mobmanip-replay.js).
  /// \param title The page's title. \param fps The run's frame rate (shown, not used to place keys).
  ReplayHtmlWriter(std::string viewer_js, std::string title, double fps, Write write_html, Write write_glb = {});
  void begin(const sim::SceneDescription& scene) override;
  void frame(const sim::ScenePoses& poses) override;
  /// \brief Writes the .glb (when asked) and the page: the first call after begin(). Both are attempted even
  /// when the first throws; the first exception is rethrown. \return The number of keys.
  int end() override;

  /// The page as end() writes it, from what was received so far.
  std::string html() const;
  const ReplaySeries& series() const { return series_; }

 private:
  ReplayWriter replay_;
  ReplaySeries series_;
  std::string viewer_js_;
  Write write_html_, write_glb_;
  bool begun_ = false, written_ = false;
};

}  // namespace mobmanip::render
