#include "sim/closed_loop/loop_monitor.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "runtime/fixed_text.hpp"
#include "runtime/registry.hpp"

namespace gondola::closed_loop {

namespace {
const char* mode_name(uint8_t m) {
  switch (m) {
    case 0: return "stop";
    case 1: return "goto";
    case 2: return "sine_scan";
    case 3: return "science";
  }
  return "?";
}
}  // namespace

LoopMonitor::LoopMonitor(std::string name) : Component(std::move(name)) {}

void LoopMonitor::on_step(const Tick&) {
  if (score.updated()) ++scores_seen_;
  if (score.stale()) {
    ++stale_steps_;
    scratch_.valid = true;
    format_text(scratch_.text, "no score from the plant's process for %.1f s",
                score.has_value() ? static_cast<double>(score.age_ns()) * 1e-9 : 0.0);
    shown_.write(scratch_);
    return;
  }
  const msg::LoopScore& s = score.value();
  last_rate_err_ = s.rate_err_rms_dps();
  last_true_err_ = s.rate_err_rms_true_dps();
  // The modes' status is shown only while it is fresh: a dead or held flight computer's last
  // status is not its present one.
  std::array<char, 96> status{};
  if (mode_status.has_value() && !mode_status.stale()) {
    const std::string_view text = text_of(mode_status->status());
    format_text(status, "%.*s", static_cast<int>(text.size()), text.data());
  } else {
    format_text(status, "modes: no status for %.1f s",
                mode_status.has_value() ? static_cast<double>(mode_status.age_ns()) * 1e-9 : 0.0);
  }
  const char* mode = mode_status.has_value() && !mode_status.stale() ? mode_name(mode_status->mode()) : "?";
  scratch_.valid = true;
  format_text(scratch_.text, "t %6.1f s  %-9s az %7.2f  rate %+6.2f/%+6.2f dps  err rms %.4f (true %.4f)  RW %+7.1f dps  el %.3f%s%s",
              s.sim_time_s(), mode, s.az_deg(), s.rate_request_dps(), s.rate_measured_dps(),
              s.rate_err_rms_dps(), s.rate_err_rms_true_dps(), s.rw_speed_dps(), s.el_deg(),
              status[0] ? "  " : "", status.data());
  shown_.write(scratch_);
}

bool LoopMonitor::live_status(std::string& line) {
  shown_.read(reader_);
  if (!reader_.valid) return false;
  line.assign(text_of(reader_.text));
  return true;
}

void LoopMonitor::report(MetricSink& sink) const {
  sink.metric("scores_received", static_cast<double>(scores_seen_));
  sink.metric("stale_steps", static_cast<double>(stale_steps_));
  sink.metric("last_rate_err_rms_dps", last_rate_err_);
  sink.metric("last_rate_err_rms_true_dps", last_true_err_);
}

GONDOLA_COMPONENT(LoopMonitor, "a console line of a distributed closed-loop run (score, mode, health)");

}  // namespace gondola::closed_loop
