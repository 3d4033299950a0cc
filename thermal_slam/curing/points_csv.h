#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_POINTS_CSV_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_POINTS_CSV_H_

#include <string>

#include "thermal_slam/curing/site_analysis.h"
#include "thermal_slam/curing/site_series.h"

namespace thermal_slam {
namespace curing {

// The header of points.csv.
extern const char kPointsCsvHeader[];

// points.csv: one row per (point, sample) in point order, then time order:
// the point (id, wall id and name, x y z in the site frame, u v on the wall),
// the sample (session, ISO time, hours since the pour, temperature, standard
// deviation, views, interpolation gap before it in hours) and the maturity
// there (Nurse-Saul degC h, equivalent age h, strength MPa), and per point
// the time it reached the required strength and whether it has a long gap. A
// point without samples has one row with the sample fields empty. Wall names
// are quoted ("" doubled).
std::string FormatPointsCsv(const SiteSeries& site,
                            const SiteAnalysis& analysis);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_POINTS_CSV_H_
