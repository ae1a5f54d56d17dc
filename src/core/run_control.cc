#include "core/run_control.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace antenna {

RunControl::RunControl() : start_(Clock::now()), last_report_(start_) {}

RunControl::RunControl(ClockSource now) : now_(std::move(now)), start_(Now()), last_report_(start_) {}

void RunControl::set_time_limit_s(double seconds) { time_limit_s_ = seconds; }

void RunControl::set_progress(ProgressSink sink, double quiet_s) {
  sink_ = std::move(sink);
  quiet_s_ = quiet_s;
}

double RunControl::ElapsedS() const {
  return std::chrono::duration<double>(Now() - start_).count();
}

bool RunControl::TimeUp() const { return time_limit_s_ > 0.0 && ElapsedS() >= time_limit_s_; }

double RunControl::RemainingS() const {
  if (time_limit_s_ <= 0.0) return std::numeric_limits<double>::infinity();
  return std::max(0.0, time_limit_s_ - ElapsedS());
}

void RunControl::Report(const std::string& what, double done, double total, const char* unit,
                        Clock::time_point phase_start) const {
  if (!sink_) return;
  std::lock_guard<std::mutex> lock(report_mutex_);
  if (progress_depth_ > 0) return;
  Line(what, done, total, unit, phase_start);
}

RunControl::Progress::Progress(const RunControl* control, std::string what, double total, const char* unit)
    : control_(control),
      what_(std::move(what)),
      total_(total),
      unit_(unit),
      start_(control ? control->Now() : Clock::now()) {
  if (!control_) return;
  std::lock_guard<std::mutex> lock(control_->report_mutex_);
  outermost_ = control_->progress_depth_ == 0;
  ++control_->progress_depth_;
}

RunControl::Progress::~Progress() {
  if (!control_) return;
  std::lock_guard<std::mutex> lock(control_->report_mutex_);
  --control_->progress_depth_;
}

void RunControl::Progress::Advance(double units) {
  if (!control_ || !outermost_ || !control_->sink_) return;
  double done = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ += units;
    done = done_;
  }
  std::lock_guard<std::mutex> lock(control_->report_mutex_);
  control_->Line(what_, done, total_, unit_, start_);
}

void RunControl::Line(const std::string& what, double done, double total, const char* unit,
                      Clock::time_point phase_start) const {
  const Clock::time_point now = Now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < quiet_s_ || std::chrono::duration<double>(now - last_report_).count() < 1.0) return;
  last_report_ = now;
  const double fraction = total > 0.0 ? std::clamp(done / total, 0.0, 1.0) : 0.0;
  char line[256];
  if (fraction > 0.0) {
    std::snprintf(line, sizeof line, "%s: %.4g / %.4g %s (%.0f %%), about %.0f s left",
                  what.c_str(), done, total, unit, 100.0 * fraction,
                  std::chrono::duration<double>(now - phase_start).count() * (1.0 - fraction) / fraction);
  } else {
    std::snprintf(line, sizeof line, "%s: %.4g / %.4g %s", what.c_str(), done, total, unit);
  }
  sink_(line);
}

}  // namespace antenna
