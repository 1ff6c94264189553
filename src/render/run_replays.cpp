// The replay outputs of a run, shared by rover_sim and the Python package.
#include "mobmanip/render/run_replays.hpp"

#include <fstream>
#include <iterator>
#include <utility>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/package_path.hpp"

namespace mobmanip::render {

std::string load_web_viewer_script(const std::vector<std::string>& fallbacks, const std::string& what) {
  std::vector<std::string> candidates;
  for (const std::string& folder : sim::data_directories()) candidates.push_back(folder + "/web/mobmanip-replay.js");
  candidates.insert(candidates.end(), fallbacks.begin(), fallbacks.end());
  for (const std::string& path : candidates) {
    std::ifstream in(path, std::ios::binary);
    if (in) return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  throw sim::InputError(what +
                        ": the web viewer (web/mobmanip-replay.js) is in none of the data folders or the build "
                        "tree (set MOBMANIP_DATA_DIR to the installed share/mobmanip)");
}

RunReplays::RunReplays(const std::string& glb_path, const std::string& glb_what, const std::string& html_path,
                       const std::string& html_what, std::string viewer_js, std::string title, double fps) {
  if (!html_path.empty()) {  // the page, and the .glb it embeds when that is asked for too
    html_file_ = std::make_unique<sim::OutputFile>(html_path, html_what);
    if (!glb_path.empty()) glb_file_ = std::make_unique<sim::OutputFile>(glb_path, glb_what);
    html_ =
        std::make_unique<ReplayHtmlWriter>(std::move(viewer_js), std::move(title), fps, sim::commit_whole(*html_file_),
                                           glb_file_ ? sim::commit_whole(*glb_file_) : ReplayWriter::Write{});
  } else if (!glb_path.empty()) {
    glb_file_ = std::make_unique<sim::OutputFile>(glb_path, glb_what);
    glb_ = std::make_unique<ReplayWriter>(sim::commit_whole(*glb_file_));
  }
}

sim::FrameSink* RunReplays::sink() const {
  if (html_) return html_.get();
  return glb_.get();
}

}  // namespace mobmanip::render
