#include "thermal_slam/offline_run.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "glog/logging.h"
#include "io/builtin_sources.h"
#include "sensor/sensor_source.h"
#include "thermal_slam/app/options_validation.h"
#include "thermal_slam/live/live_slam.h"

namespace thermal_slam {
namespace {

// Messages LiveSlam rejects are counted; the first ones are logged.
constexpr int64_t kMaxRejectionsLogged = 5;

// Prints "42.0 %  RTF 3.1x  ETA 12 s" lines: in place on a terminal, else every
// tenth of the input.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool enabled)
      : enabled_(enabled), on_terminal_(::isatty(STDERR_FILENO) != 0) {}

  void Update(double fraction, double data_seconds, double wall_seconds) {
    if (!enabled_) return;
    const int tenth = static_cast<int>(fraction * 10.);
    const bool due = on_terminal_
                         ? wall_seconds - last_print_s_ >= kTerminalPeriodS
                         : tenth > last_tenth_;
    if (!due) return;
    last_print_s_ = wall_seconds;
    last_tenth_ = tenth;
    const double rtf = wall_seconds > 0. ? data_seconds / wall_seconds : 0.;
    // Extrapolated from the first messages, the ETA would be hours.
    const std::string eta =
        fraction >= kMinFractionForEta
            ? absl::StrFormat("%.0f s",
                              wall_seconds * (1. - fraction) / fraction)
            : std::string("-");
    std::fprintf(stderr, "%s%5.1f %%  real-time factor %.1fx  ETA %s%s",
                 on_terminal_ ? "\r" : "", 100. * fraction, rtf, eta.c_str(),
                 on_terminal_ ? "   " : "\n");
    std::fflush(stderr);
  }

  void Finish() {
    if (enabled_ && on_terminal_) std::fprintf(stderr, "\n");
  }

 private:
  static constexpr double kTerminalPeriodS = 0.5;
  static constexpr double kMinFractionForEta = 0.01;
  const bool enabled_;
  const bool on_terminal_;
  double last_print_s_ = -1.;
  int last_tenth_ = -1;
};

}  // namespace

absl::StatusOr<OfflineRunResult> RunOffline(
    const proto::ThermalSlamOptions& options,
    const OfflineRunOptions& run_options) {
  // Before anything is built: a bad value is an error naming its key.
  if (absl::Status status = app::ValidateThermalSlamOptions(options);
      !status.ok()) {
    return status;
  }
  std::error_code error;
  std::filesystem::create_directories(run_options.output_dir, error);
  if (error) {
    return absl::UnavailableError(absl::StrCat("cannot create output folder ",
                                               run_options.output_dir, ": ",
                                               error.message()));
  }
  io::RegisterBuiltinSources();
  absl::StatusOr<std::unique_ptr<sensor::SensorSource>> source =
      sensor::CreateSensorSource(options, run_options.inputs);
  if (!source.ok()) return source.status();

  // The same path as live use: every message through LiveSlam::Push.
  LiveSlamOptions live_options;
  live_options.load_state = run_options.load_state;
  live_options.localize_only = run_options.localize_only;
  live_options.site_name = run_options.site_name;
  live_options.hours_since_pour = run_options.hours_since_pour;
  live_options.inputs = run_options.inputs;
  live_options.reference_temperatures = run_options.reference_temperatures;
  live_options.reference_fit = run_options.reference_fit;
  absl::StatusOr<std::unique_ptr<LiveSlam>> slam =
      LiveSlam::Create(options, std::move(live_options));
  if (!slam.ok()) return slam.status();

  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_seconds = [&wall_start]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                         wall_start)
        .count();
  };
  ProgressPrinter progress(run_options.show_progress);
  std::optional<common::Time> first_time;
  common::Time last_time;
  absl::Status input_status;
  int64_t num_rejected = 0;
  for (;;) {
    absl::StatusOr<std::optional<sensor::SensorMessage>> message =
        (*source)->Next();
    if (!message.ok()) {
      input_status = message.status();
      break;
    }
    if (!message->has_value()) break;
    const common::Time time = sensor::GetTime(**message);
    if (!first_time.has_value()) first_time = time;
    last_time = std::max(last_time, time);
    if (absl::Status status = (*slam)->Push(std::move(**message));
        !status.ok() && ++num_rejected <= kMaxRejectionsLogged) {
      LOG(WARNING) << status;
    }
    progress.Update((*source)->Progress(),
                    common::ToSeconds(last_time - *first_time), wall_seconds());
  }
  absl::StatusOr<OfflineRunResult> result =
      (*slam)->Finish(run_options.output_dir);
  progress.Finish();
  if (!result.ok()) return result.status();
  result->report = (*source)->report();
  result->input_status = std::move(input_status);
  return result;
}

}  // namespace thermal_slam
