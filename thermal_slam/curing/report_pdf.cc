#include "thermal_slam/curing/report_pdf.h"

#include <stdio.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace thermal_slam {
namespace curing {
namespace {

// Chromium waits this long (virtual time, ms) for the page's scripts (the 3D
// view) before printing.
constexpr int kScriptBudgetMs = 15000;

// 'text' as one shell word.
std::string ShellQuoted(const std::string& text) {
  return absl::StrCat("'", absl::StrReplaceAll(text, {{"'", "'\\''"}}), "'");
}

// Runs 'command' through the shell; its exit code and output (stdout and
// stderr).
int Run(const std::string& command, std::string* output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) {
    output->append(buffer, n);
  }
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

absl::Status PrintReportToPdf(const std::string& html_path,
                              const std::string& pdf_path) {
  std::string output;
  if (Run("command -v chromium", &output) != 0) {
    return absl::FailedPreconditionError(
        "printing the report to PDF needs chromium; "
        "scripts/install_dependencies.sh installs it");
  }
  // A profile of its own: a user's running Chromium keeps its lock on theirs.
  char profile[] = "/tmp/thermal_slam_pdf_XXXXXX";
  if (mkdtemp(profile) == nullptr) {
    return absl::UnavailableError("cannot make a temporary Chromium profile");
  }
  std::error_code error;
  std::filesystem::remove(pdf_path, error);
  const std::string url =
      absl::StrCat("file://", std::filesystem::absolute(html_path).string());
  output.clear();
  const int code = Run(
      absl::StrCat(
          "chromium --headless --no-sandbox --disable-gpu --disable-quic "
          "--no-first-run --disable-background-networking "
          "--disable-component-update --disable-sync --no-pdf-header-footer "
          "--user-data-dir=",
          ShellQuoted(profile), " --virtual-time-budget=", kScriptBudgetMs,
          " --print-to-pdf=", ShellQuoted(pdf_path), " ", ShellQuoted(url)),
      &output);
  std::filesystem::remove_all(profile, error);
  char magic[5] = {};
  std::ifstream(pdf_path, std::ios::binary).read(magic, 4);
  if (code != 0 || std::string(magic) != "%PDF") {
    return absl::InternalError(
        absl::StrCat("chromium did not print ", html_path, " to ", pdf_path,
                     " (exit code ", code, "): ", output.substr(0, 2000)));
  }
  return absl::OkStatus();
}

}  // namespace curing
}  // namespace thermal_slam
