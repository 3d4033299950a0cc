"""Macros mirroring the CMake build (root CMakeLists.txt, proto/CMakeLists.txt).

Sources are globbed, never listed: a new file in a folder is built without BUILD edits.
"""

load("@thermal_slam_paths//:paths.bzl", "BINARY_DIR", "SHARED_DIR", "SOURCE_DIR")

WARNINGS = ["-Wall", "-Wextra"]

def _string_define(name, value):
    # `defines` are shell-tokenized: the escaped quotes survive as a C string literal.
    return '%s=\\"%s\\"' % (name, value)

# THERMAL_SLAM_SOURCE_DIR for the libraries (common/lua_configuration.cc finds the
# shipped configuration_files/ with it), all three for the tests, as in CMake.
LIBRARY_DEFINES = [_string_define("THERMAL_SLAM_SOURCE_DIR", SOURCE_DIR)]
TEST_DEFINES = LIBRARY_DEFINES + [
    _string_define("THERMAL_SLAM_SHARED_DIR", SHARED_DIR),
    _string_define("THERMAL_SLAM_BINARY_DIR", BINARY_DIR),
]

_NOT_LIBRARY = ["**/*_test.cc", "**/*_benchmark.cc", "**/*_main.cc"]

def thermal_slam_module(name, deps = [], test_deps = []):
    """The library `name` from this folder's *.cc (recursively; *_test.cc,
    *_benchmark.cc and *_main.cc excluded) and, when there are any, the GoogleTest
    binary `<folder>_tests` from its *_test.cc (gtest_main from the system).
    """
    native.cc_library(
        name = name,
        srcs = native.glob(["**/*.cc"], exclude = _NOT_LIBRARY),
        hdrs = native.glob(["**/*.h"]),
        copts = WARNINGS,
        local_defines = LIBRARY_DEFINES,
        deps = deps,
        visibility = ["//visibility:public"],
    )
    test_sources = native.glob(["**/*_test.cc"])
    if test_sources:
        folder = native.package_name().split("/")[-1]
        native.cc_test(
            name = folder + "_tests",
            srcs = test_sources,
            copts = WARNINGS,
            local_defines = TEST_DEFINES,
            # The tests read the shipped Lua files through THERMAL_SLAM_SOURCE_DIR;
            # declaring them reruns the tests when they change.
            data = ["//:configuration_files"],
            deps = [":" + name, "@gtest"] + test_deps,
            size = "large",
        )

def thermal_slam_proto_library(name, srcs, deps = []):
    """Compiles `srcs` (.proto files of this package) with the system protoc into
    one cc_library; headers are included as "<package>/<name>.pb.h".
    """
    package = native.package_name()
    outs = []
    for src in srcs:
        stem = src[:-len(".proto")]
        outs.append(stem + ".pb.h")
        outs.append(stem + ".pb.cc")
        native.genrule(
            name = stem.replace("/", "_") + "_pb_gen",
            # Every .proto is an input: protoc reads the imported ones.
            srcs = srcs,
            outs = [stem + ".pb.h", stem + ".pb.cc"],
            cmd = "protoc --proto_path=. --cpp_out=$(GENDIR) %s/%s" % (package, src),
            message = "protoc %s/%s" % (package, src),
        )
    native.cc_library(
        name = name,
        srcs = [out for out in outs if out.endswith(".cc")],
        hdrs = [out for out in outs if out.endswith(".h")],
        deps = deps + ["@protobuf"],
        visibility = ["//visibility:public"],
    )
