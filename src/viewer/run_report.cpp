#include "sweepwatch/viewer/run_report.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

#include "sweepwatch/viewer/scene_json.hpp"
#include "sweepwatch/viewer/viewer_server.hpp"

namespace sweepwatch::viewer {
namespace {

// Text inlined into a <script> element must not close it early.
void append_script_safe(std::string& out, std::string_view text) {
  std::size_t from = 0;
  for (std::size_t at = text.find("</"); at != std::string_view::npos; at = text.find("</", from)) {
    out.append(text.substr(from, at - from));
    out.append("<\\/");
    from = at + 2;
  }
  out.append(text.substr(from));
}

constexpr std::string_view kScriptTag = R"(<script src="viewer.js"></script>)";

}  // namespace

RunRecorder::RunRecorder(const Scenario& scenario, const SweptVolume& robot_sweep, const RunReportOptions& options)
    : options_(options), scene_(make_scene_info(scenario, robot_sweep, options.limits)), builder_(scenario, robot_sweep, options.limits),
      workspace_(scenario.monitor.grid_spacing_m, options.limits) {
  builder_.reserve(scratch_);
}

void RunRecorder::record(const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input) {
  if (event.has_frame) {
    ++frames_;
    if (!event.frame_accepted) ++rejected_;
  }
  history_.push_back(history_record(event, rejected_));
  const bool first = keyframes_.empty();
  if (!first && event.time < last_keyframe_time_ + options_.keyframe_period_s && event.verdict == last_verdict_) return;
  if (input == nullptr && !first && event.verdict == last_verdict_) return;  // ticks only when the verdict changes
  builder_.capture(event, monitor, input, scratch_);
  builder_.complete(scratch_, workspace_);
  FrameSnapshot& snap = keyframes_.emplace_back(scratch_);
  if (input == nullptr && keyframes_.size() > 1) snap.joints = keyframes_[keyframes_.size() - 2].joints;  // a tick shows the last pose
  snap.frames = frames_;
  snap.frames_rejected = rejected_;
  last_keyframe_time_ = event.time;
  last_verdict_ = event.verdict;
}

void RunRecorder::record_person(std::size_t person, const MonitorEvent& event, const Monitor& monitor, const SkeletonFrame* input) {
  if (!builder_.several_people()) {
    record(event, monitor, input);
    return;
  }
  if (event.has_frame) {
    ++frames_;
    if (!event.frame_accepted) ++rejected_;
  }
  builder_.note_person(person, event, monitor, input);
}

namespace {

// Whether a person's verdict, or who is shown, differs between two cell snapshots.
bool people_changed(const FrameSnapshot& a, const FrameSnapshot& b) {
  if (a.people.size() != b.people.size()) return true;
  for (std::size_t p = 0; p < a.people.size(); ++p) {
    const FrameSnapshot& x = a.people[p];
    const FrameSnapshot& y = b.people[p];
    if (x.shown != y.shown || (x.shown && (x.verdict != y.verdict || x.reason != y.reason))) return true;
  }
  return false;
}

}  // namespace

void RunRecorder::record_cell(const CellEvent& cell, PeopleSet expected) {
  if (!builder_.several_people()) return;
  builder_.capture_cell(cell, expected, scratch_);
  history_.push_back(builder_.end_cycle(cell, rejected_));
  const bool first = keyframes_.empty();
  const bool changed = first || cell.verdict != last_verdict_ || people_changed(scratch_, keyframes_.back());
  if (!changed && (!cell.has_frame || cell.time < last_keyframe_time_ + options_.keyframe_period_s)) return;
  builder_.complete(scratch_, workspace_);
  FrameSnapshot& snap = keyframes_.emplace_back(scratch_);
  snap.frames = frames_;
  snap.frames_rejected = rejected_;
  last_keyframe_time_ = cell.time;
  last_verdict_ = cell.verdict;
}

void RunRecorder::write(const std::filesystem::path& html) const {
  const std::string_view page = viewer_page();
  const std::size_t tag = page.find(kScriptTag);
  if (tag == std::string_view::npos) throw std::logic_error("viewer page has no script tag to inline into");
  std::string data = R"({"scene":)";
  data += scene_json(scene_);
  data += R"(,"keyframes":[)";
  for (std::size_t i = 0; i < keyframes_.size(); ++i) {
    if (i > 0) data += ',';
    data += snapshot_json(keyframes_[i], i + 1, scene_.run_id);
  }
  data += R"(],"history":)";
  data += history_json(history_);
  data += '}';

  std::string out;
  out.reserve(page.size() + data.size() + viewer_script().size() + 256);
  out.append(page.substr(0, tag));
  out.append("<script>window.SWEEPWATCH_REPORT = ");
  append_script_safe(out, data);
  out.append(";</script>\n<script>");
  append_script_safe(out, viewer_script());
  out.append("</script>");
  out.append(page.substr(tag + kScriptTag.size()));

  std::ofstream f(html, std::ios::binary);
  f.write(out.data(), static_cast<std::streamsize>(out.size()));
  if (!f) throw std::runtime_error("cannot write run report " + html.string());
}

}  // namespace sweepwatch::viewer
