#ifndef THERMAL_SLAM_THERMAL_SLAM_CURING_REPORT_PDF_H_
#define THERMAL_SLAM_THERMAL_SLAM_CURING_REPORT_PDF_H_

#include <string>

#include "absl/status/status.h"

namespace thermal_slam {
namespace curing {

// Prints 'html_path' (the report) to 'pdf_path' with headless Chromium's
// print-to-PDF (the report's print styles, no header and footer), after its
// scripts ran. Errors: chromium not installed (scripts/install_dependencies.sh
// installs it), Chromium failing (with its output), no PDF written.
absl::Status PrintReportToPdf(const std::string& html_path,
                              const std::string& pdf_path);

}  // namespace curing
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_THERMAL_SLAM_CURING_REPORT_PDF_H_
