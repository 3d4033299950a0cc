#include "thermal_slam/curing/alerts.h"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

#include "thermal_slam/curing/temperature_history.h"

namespace thermal_slam {
namespace curing {
namespace {

Alert MakeAlert(AlertKind kind, const MeasurementPoint& point,
                const Sample& sample, double value, double threshold) {
  Alert alert;
  alert.kind = kind;
  alert.point_id = point.id;
  alert.wall_id = point.wall_id;
  alert.session_id = sample.session_id;
  alert.position = point.position;
  alert.u = point.u;
  alert.v = point.v;
  alert.time = sample.time;
  alert.value = value;
  alert.threshold = threshold;
  return alert;
}

}  // namespace

std::string AlertKindName(AlertKind kind) {
  switch (kind) {
    case AlertKind::kBelowMinimum:
      return "below minimum";
    case AlertKind::kCoolingRate:
      return "cooling rate";
    case AlertKind::kDifferential:
      return "differential";
  }
  return "unknown";
}

std::vector<Alert> FindBelowMinimumAlerts(
    const SiteSeries& site, const proto::CuringAlertOptions& options) {
  std::vector<Alert> alerts;
  for (const MeasurementPoint& point : site.points) {
    for (const Sample& sample : point.samples) {
      if (sample.temperature < options.minimum_temperature()) {
        alerts.push_back(MakeAlert(AlertKind::kBelowMinimum, point, sample,
                                   sample.temperature,
                                   options.minimum_temperature()));
      }
    }
  }
  return alerts;
}

std::vector<Alert> FindCoolingRateAlerts(
    const SiteSeries& site, const proto::CuringAlertOptions& options) {
  std::vector<Alert> alerts;
  for (const MeasurementPoint& point : site.points) {
    for (size_t i = 1; i < point.samples.size(); ++i) {
      const Sample& a = point.samples[i - 1];
      const Sample& b = point.samples[i];
      const double hours = HoursBetween(a.time, b.time);
      if (hours < options.min_cooling_interval_hours() || hours <= 0.) {
        continue;
      }
      const double rate = (a.temperature - b.temperature) / hours;
      if (rate > options.max_cooling_rate()) {
        alerts.push_back(MakeAlert(AlertKind::kCoolingRate, point, b, rate,
                                   options.max_cooling_rate()));
      }
    }
  }
  return alerts;
}

std::vector<Alert> FindDifferentialAlerts(
    const SiteSeries& site, const proto::CuringAlertOptions& options) {
  // (wall, session) -> the coldest and warmest (point, sample).
  using Extreme = std::pair<const MeasurementPoint*, const Sample*>;
  std::map<std::pair<int64_t, int64_t>, std::pair<Extreme, Extreme>> extremes;
  for (const MeasurementPoint& point : site.points) {
    for (const Sample& sample : point.samples) {
      const auto key = std::make_pair(point.wall_id, sample.session_id);
      auto it = extremes.find(key);
      if (it == extremes.end()) {
        extremes.emplace(key, std::make_pair(Extreme(&point, &sample),
                                             Extreme(&point, &sample)));
        continue;
      }
      if (sample.temperature < it->second.first.second->temperature) {
        it->second.first = Extreme(&point, &sample);
      }
      if (sample.temperature > it->second.second.second->temperature) {
        it->second.second = Extreme(&point, &sample);
      }
    }
  }
  std::vector<Alert> alerts;
  for (const auto& [key, pair] : extremes) {
    const auto& [coldest, warmest] = pair;
    const double difference =
        warmest.second->temperature - coldest.second->temperature;
    if (difference <= options.max_differential()) continue;
    Alert alert =
        MakeAlert(AlertKind::kDifferential, *coldest.first, *coldest.second,
                  difference, options.max_differential());
    alert.other_point_id = warmest.first->id;
    alert.other_position = warmest.first->position;
    alerts.push_back(alert);
  }
  return alerts;
}

std::vector<Alert> FindAlerts(const SiteSeries& site,
                              const proto::CuringAlertOptions& options) {
  std::vector<Alert> alerts = FindBelowMinimumAlerts(site, options);
  for (std::vector<Alert> more : {FindCoolingRateAlerts(site, options),
                                  FindDifferentialAlerts(site, options)}) {
    alerts.insert(alerts.end(), more.begin(), more.end());
  }
  std::sort(alerts.begin(), alerts.end(), [](const Alert& a, const Alert& b) {
    return std::make_tuple(a.time, static_cast<int>(a.kind), a.point_id) <
           std::make_tuple(b.time, static_cast<int>(b.kind), b.point_id);
  });
  return alerts;
}

}  // namespace curing
}  // namespace thermal_slam
