#pragma once
/// \file
/// \brief The replay outputs of one run, made the same way by rover_sim (`--replay`, `--replay-html`) and
/// by Python's `mobmanip.run(replay=..., replay_html=...)`: the glTF binary (ReplayWriter), the web page
/// (ReplayHtmlWriter), or both from one .glb (docs/viewer.md).

#include <memory>
#include <string>
#include <vector>

#include "mobmanip/render/replay_html.hpp"
#include "mobmanip/render/replay_writer.hpp"
#include "mobmanip/sim/output_file.hpp"
#include "mobmanip/sim/run.hpp"

namespace mobmanip::render {

/// \brief The replay page's viewer script (web/mobmanip-replay.js): from the first data folder that has it
/// (sim::data_directories(): an install's share/mobmanip, the Python package's data), else from the first
/// of `fallbacks` that opens (e.g. the build tree's bundle).
/// \param what The option that asked for it, for the message ("option --replay-html", "replay_html").
/// \throws sim::InputError "WHAT: the web viewer (web/mobmanip-replay.js) is in none of the data folders ..."
std::string load_web_viewer_script(const std::vector<std::string>& fallbacks, const std::string& what);

/// \brief The replay files of a run: opened by the constructor (a path that cannot be written is an
/// InputError before the run starts), each written whole when the run ends, also after a failure midway.
class RunReplays {
 public:
  /// \param glb_path The .glb, or empty. \param html_path The page, or empty.
  /// \param glb_what, html_what The options' names in messages (e.g. "--replay", "--replay-html").
  /// \param viewer_js The page's viewer script (load_web_viewer_script()); unused without html_path.
  /// \param title The page's title (the world's file name). \param fps The run's frame rate.
  RunReplays(const std::string& glb_path, const std::string& glb_what, const std::string& html_path,
             const std::string& html_what, std::string viewer_js, std::string title, double fps);
  /// The sink that writes them (add it to the run's frame sinks); null when neither path was given.
  sim::FrameSink* sink() const;

 private:
  std::unique_ptr<sim::OutputFile> glb_file_, html_file_;
  std::unique_ptr<ReplayWriter> glb_;
  std::unique_ptr<ReplayHtmlWriter> html_;
};

}  // namespace mobmanip::render
