workspace(name = "thermal_slam")

# Everything external is generated from this machine's Debian packages: no downloads.
load("//bazel:repositories.bzl", "thermal_slam_repositories")

thermal_slam_repositories()
