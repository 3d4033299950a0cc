#!/usr/bin/python3
"""Checks that Bazel builds the same unit tests as CMake.

CMake's list: the GoogleTest binaries CTest knows (`ctest --show-only=json-v1` in the
CMake build folder, tests with --gtest_filter; the integration binary is left out,
Bazel builds unit tests only),
each asked for its tests with --gtest_list_tests. Bazel's list: every cc_test of
`bazel query`, its binary under bazel-bin asked the same way. Both sides must have the
same binaries (CMake's `<folder>_tests` is Bazel's `//<folder>:<folder>_tests`) and
each binary the same test names. Prints every difference and exits 1 on any.

Usage: compare_test_lists.py [--cmake-build-dir DIR]   (default: <repo>/build)
Both builds must be current (scripts/test.sh runs it after ctest and bazel test).
"""

import argparse
import json
import os
import subprocess
import sys

# CMake test binaries that are not unit tests (tests/*_test.cc need the program).
CMAKE_ONLY_BINARIES = {"integration_tests"}


def gtest_names(binary):
    """The full test names ('Suite.Test', 'Prefix/Suite.Test/0') of a GoogleTest
    binary, as gtest_discover_tests registers them."""
    result = subprocess.run([binary, "--gtest_list_tests"], capture_output=True,
                            text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"{binary} --gtest_list_tests failed ({result.returncode}):\n"
                 f"{result.stdout}{result.stderr}")
    names = set()
    suite = None
    for number, line in enumerate(result.stdout.splitlines(), 1):
        text = line.split("#", 1)[0].rstrip()  # drop '# GetParam() = ...'
        if not text or text.startswith("Running main() from "):  # gtest_main's banner
            continue
        if not line.startswith(" "):
            if not text.endswith("."):
                sys.exit(f"{binary} --gtest_list_tests, line {number}: expected a "
                         f"test suite 'Name.', got {line!r}")
            suite = text
        elif suite is None:
            sys.exit(f"{binary} --gtest_list_tests, line {number}: test {text!r} "
                     "before any test suite")
        else:
            names.add(suite + text.strip())
    return names


def cmake_binaries(build_dir):
    """{binary name: path} of the GoogleTest binaries CTest runs."""
    if not os.path.isfile(os.path.join(build_dir, "CTestTestfile.cmake")):
        sys.exit(f"{build_dir}: not a CMake build folder with tests (run "
                 "scripts/build.sh, or give --cmake-build-dir)")
    result = subprocess.run(["ctest", "--show-only=json-v1"], cwd=build_dir,
                            capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"ctest --show-only=json-v1 in {build_dir} failed:\n{result.stderr}")
    binaries = {}
    for test in json.loads(result.stdout).get("tests", []):
        command = test.get("command")
        if not command:
            sys.exit(f"{build_dir}: CTest test {test.get('name')!r} has no command "
                     "(is the CMake build complete?)")
        # GoogleTest cases (gtest_discover_tests) only, not script tests.
        if any(arg.startswith("--gtest_filter=") for arg in command[1:]):
            binaries[os.path.basename(command[0])] = command[0]
    return {name: path for name, path in binaries.items()
            if name not in CMAKE_ONLY_BINARIES}


def bazel_binaries(root):
    """{binary name: path} of every cc_test of the Bazel workspace."""
    def bazel(*args):
        result = subprocess.run(["bazel", *args], cwd=root, capture_output=True,
                                text=True, check=False)
        if result.returncode != 0:
            sys.exit(f"bazel {' '.join(args)} failed:\n{result.stderr}")
        return result.stdout
    bin_dir = bazel("info", "bazel-bin").strip()
    binaries = {}
    for label in bazel("query", "kind(cc_test, //...)").split():
        package, name = label[2:].split(":")
        if name in binaries:
            sys.exit(f"two Bazel tests named {name}: {binaries[name]} and {label}")
        binaries[name] = os.path.join(bin_dir, package, name)
    return binaries


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cmake-build-dir", default=os.path.join(root, "build"))
    args = parser.parse_args()

    cmake = cmake_binaries(args.cmake_build_dir)
    bazel = bazel_binaries(root)
    differences = []
    for name in sorted(cmake.keys() - bazel.keys()):
        differences.append(f"{name}: built by CMake, no Bazel cc_test")
    for name in sorted(bazel.keys() - cmake.keys()):
        differences.append(f"{name}: a Bazel cc_test CMake does not build")
    total = 0
    for name in sorted(cmake.keys() & bazel.keys()):
        for path in (cmake[name], bazel[name]):
            if not os.access(path, os.X_OK):
                sys.exit(f"{path}: missing (build it first)")
        cmake_tests = gtest_names(cmake[name])
        bazel_tests = gtest_names(bazel[name])
        total += len(cmake_tests)
        for test in sorted(cmake_tests - bazel_tests):
            differences.append(f"{name}: {test} only in CMake")
        for test in sorted(bazel_tests - cmake_tests):
            differences.append(f"{name}: {test} only in Bazel")
    if differences:
        print("Bazel and CMake build different unit tests:")
        print("\n".join("  " + d for d in differences))
        return 1
    print(f"Bazel and CMake build the same {len(cmake)} unit test binaries "
          f"({total} tests): {', '.join(sorted(cmake))}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
