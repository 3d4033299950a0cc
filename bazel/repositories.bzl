"""Repositories for an offline build with Debian's bazel-bootstrap (Bazel 4.2.3).

Nothing is downloaded: every external repository is generated from files on this
machine.

- rules_cc, rules_java, rules_proto, rules_python: Bazel 4.2.3's own @bazel_tools loads
  a few rules from these; each generated `defs.bzl` forwards to the native rule of the
  same name (Debian's bazel-rules-cc is too new for Bazel 4.2.3).
- remote_coverage_tools: every cc_test refers to it; coverage is not used, so empty
  filegroups with the expected names suffice.
- One repository per system library (Debian packages from
  scripts/install_dependencies.sh): header folders outside /usr/include are symlinked
  in and exported with `includes`, link flags come from pkg-config where the package
  ships a .pc file, else from the explicit `linkopts`.
- thermal_slam_paths: the absolute source and shared-data folders the code and the
  tests are compiled with (THERMAL_SLAM_SOURCE_DIR and friends, as in CMake).
"""

# Native rules that @bazel_tools (Bazel 4.2.3) loads from the rules_* repositories.
_FORWARDED_RULES = {
    "rules_cc": {"cc": [
        "cc_binary",
        "cc_import",
        "cc_library",
        "cc_proto_library",
        "cc_test",
        "cc_toolchain",
        "cc_toolchain_suite",
        "fdo_prefetch_hints",
        "fdo_profile",
        "objc_library",
    ]},
    "rules_java": {"java": [
        "java_binary",
        "java_import",
        "java_library",
        "java_lite_proto_library",
        "java_package_configuration",
        "java_plugin",
        "java_proto_library",
        "java_runtime",
        "java_test",
        "java_toolchain",
    ]},
    "rules_proto": {"proto": [
        "proto_lang_toolchain",
        "proto_library",
    ]},
    "rules_python": {"python": [
        "py_binary",
        "py_library",
        "py_runtime",
        "py_runtime_pair",
        "py_test",
    ]},
}

def _forwarding_rules_impl(repository_ctx):
    repository_ctx.file("WORKSPACE", "workspace(name = \"%s\")\n" % repository_ctx.name)
    repository_ctx.file("BUILD", "")
    for package, rules in _FORWARDED_RULES[repository_ctx.attr.rules].items():
        repository_ctx.file(package + "/BUILD", "")
        lines = ["# Generated: forwards to the native rules of Bazel 4.2.3.", ""]
        for rule in rules:
            lines.append("def %s(**kwargs):\n    native.%s(**kwargs)\n" % (rule, rule))
        repository_ctx.file(package + "/defs.bzl", "\n".join(lines))

_forwarding_rules = repository_rule(
    implementation = _forwarding_rules_impl,
    attrs = {"rules": attr.string(mandatory = True)},
)

def _coverage_tools_stub_impl(repository_ctx):
    repository_ctx.file("WORKSPACE", "workspace(name = \"remote_coverage_tools\")\n")
    repository_ctx.file("BUILD", """# Generated: coverage is not used in this build.
package(default_visibility = ["//visibility:public"])

filegroup(name = "coverage_report_generator")

filegroup(name = "lcov_merger")
""")

_coverage_tools_stub = repository_rule(implementation = _coverage_tools_stub_impl)

def _system_library_impl(repository_ctx):
    include_dirs = list(repository_ctx.attr.include_dirs)
    linkopts = list(repository_ctx.attr.linkopts)
    defines = []
    if repository_ctx.attr.pkg_config:
        pkg_config = repository_ctx.which("pkg-config")
        if not pkg_config:
            fail("pkg-config not found (scripts/install_dependencies.sh installs it)")
        result = repository_ctx.execute(
            [pkg_config, "--cflags", "--libs"] + repository_ctx.attr.pkg_config,
        )
        if result.return_code != 0:
            fail("pkg-config %s failed (is the Debian package installed? run " %
                 " ".join(repository_ctx.attr.pkg_config) +
                 "scripts/install_dependencies.sh): " + result.stderr)
        for flag in result.stdout.replace("\n", " ").replace("\t", " ").split(" "):
            if not flag:
                continue
            if flag.startswith("-I"):
                include_dirs.append(flag[2:])
            elif flag.startswith("-D"):
                defines.append(flag[2:])
            else:
                linkopts.append(flag)

    hdrs = []
    includes = []
    for i, include_dir in enumerate(include_dirs):
        if not repository_ctx.path(include_dir).exists:
            fail("%s: header folder %s is missing (run scripts/install_dependencies.sh)" %
                 (repository_ctx.name, include_dir))
        local = "include%d" % i
        repository_ctx.symlink(include_dir, local)
        hdrs.append("%s/**" % local)
        includes.append(local)

    repository_ctx.file("WORKSPACE", "workspace(name = \"%s\")\n" % repository_ctx.name)
    repository_ctx.file("BUILD", """# Generated from the system installation (bazel/repositories.bzl).
cc_library(
    name = "{name}",
    hdrs = glob({hdrs}, exclude_directories = 1),
    includes = {includes},
    defines = {defines},
    linkopts = {linkopts},
    deps = {deps},
    visibility = ["//visibility:public"],
)
""".format(
        name = repository_ctx.name,
        hdrs = repr(hdrs),
        includes = repr(includes),
        defines = repr(defines),
        linkopts = repr(linkopts),
        deps = repr(repository_ctx.attr.deps),
    ))

# A system library as @<name>//:<name>.
system_library = repository_rule(
    implementation = _system_library_impl,
    attrs = {
        "include_dirs": attr.string_list(doc = "Header folders outside /usr/include."),
        "linkopts": attr.string_list(),
        "pkg_config": attr.string_list(doc = "pkg-config modules giving -I, -D and -l."),
        "deps": attr.string_list(doc = "Labels of other system libraries."),
    },
    local = True,
)

def _thermal_slam_paths_impl(repository_ctx):
    source_dir = repository_ctx.path(Label("@//:WORKSPACE")).dirname
    shared_dir = repository_ctx.os.environ.get("THERMAL_SLAM_SHARED_DIR")
    if not shared_dir:
        shared_dir = str(source_dir.dirname) + "/shared"
    repository_ctx.file("WORKSPACE", "workspace(name = \"thermal_slam_paths\")\n")
    repository_ctx.file("BUILD", "exports_files([\"paths.bzl\"])\n")
    repository_ctx.file("paths.bzl", """# Generated by bazel/repositories.bzl.
SOURCE_DIR = {source}
SHARED_DIR = {shared}
BINARY_DIR = {binary}
""".format(
        source = repr(str(source_dir)),
        shared = repr(shared_dir),
        # The convenience symlink Bazel creates next to WORKSPACE.
        binary = repr(str(source_dir) + "/bazel-bin"),
    ))

_thermal_slam_paths = repository_rule(
    implementation = _thermal_slam_paths_impl,
    environ = ["THERMAL_SLAM_SHARED_DIR"],
    local = True,
)

_ROSBAG_INCLUDE_DIRS = [
    "/usr/include/pluginlib",
    "/usr/include/class_loader",
    "/usr/include/rcpputils",
    "/usr/include/rcutils",
    "/usr/include/ament_index_cpp",
]

def thermal_slam_repositories():
    """Declares every external repository of the build (all local)."""
    for rules in _FORWARDED_RULES.keys():
        _forwarding_rules(name = rules, rules = rules)
    _coverage_tools_stub(name = "remote_coverage_tools")
    _thermal_slam_paths(name = "thermal_slam_paths")

    system_library(name = "threads", linkopts = ["-pthread"])
    system_library(name = "eigen", pkg_config = ["eigen3"])
    system_library(
        name = "absl",
        pkg_config = [
            "absl_status",
            "absl_statusor",
            "absl_strings",
            "absl_str_format",
            "absl_synchronization",
            "absl_time",
            "absl_flat_hash_map",
            "absl_flat_hash_set",
        ],
    )
    system_library(name = "protobuf", pkg_config = ["protobuf"], deps = ["@threads"])
    system_library(name = "gflags", linkopts = ["-lgflags"])
    system_library(name = "glog", pkg_config = ["libglog"], deps = ["@gflags"])
    system_library(name = "lua", pkg_config = ["lua5.3"])
    system_library(name = "ceres", linkopts = ["-lceres"], deps = ["@eigen", "@glog"])
    system_library(
        name = "opencv",
        include_dirs = ["/usr/include/opencv4"],
        linkopts = ["-lopencv_calib3d", "-lopencv_imgproc", "-lopencv_core"],
    )
    system_library(
        name = "opencv_imgcodecs",
        linkopts = ["-lopencv_imgcodecs"],
        deps = ["@opencv"],
    )
    system_library(name = "sqlite3", pkg_config = ["sqlite3"])
    system_library(name = "zlib", pkg_config = ["zlib"])
    system_library(name = "zstd", pkg_config = ["libzstd"])
    system_library(name = "lz4", pkg_config = ["liblz4"])
    system_library(name = "nettle", pkg_config = ["nettle"])
    system_library(name = "nanoflann")  # header only, in /usr/include
    system_library(
        name = "rosbag",
        include_dirs = _ROSBAG_INCLUDE_DIRS,
        linkopts = [
            "-lrosbag_storage",
            "-lroscpp_serialization",
            "-lrostime",
            "-lcpp_common",
            "-lconsole_bridge",
        ],
    )
    system_library(
        name = "gtest",
        linkopts = ["-lgmock", "-lgtest_main", "-lgtest"],
        deps = ["@threads"],
    )
