#ifndef THERMAL_SLAM_TESTS_FUZZ_LUA_SANDBOX_H_
#define THERMAL_SLAM_TESTS_FUZZ_LUA_SANDBOX_H_

namespace thermal_slam {
namespace fuzz {

// The Lua loader runs configuration files with Lua's standard libraries, as it
// must. A mutated input could call os.remove, include /proc files or loop
// forever, which is not a bug of the loader, so the Lua fuzz targets run this
// before the input (in the same chunk, so the input cannot undo it): a count
// hook ends any run after ~1M instructions with an error, the libraries with
// side effects (and coroutines, which the hook does not see) are removed, and
// `include` only takes names inside the configuration directories. Loops,
// functions and every table the loader converts remain.
inline constexpr char kLuaSandboxPrelude[] =
    "do local sethook, n = debug.sethook, 0 "
    "sethook(function() n = n + 1 if n > 100 then "
    "error('fuzz: instruction limit', 0) end end, '', 10000) "
    "local include_file = include "
    "include = function(name) if type(name) == 'string' and "
    "(name:sub(1, 1) == '/' or name:find('..', 1, true)) then "
    "error('fuzz: include outside the configuration directories', 0) end "
    "return include_file(name) end end "
    "os, io, debug, coroutine, package, require, dofile, loadfile, load = nil; "
    "string.rep, string.dump, table.move = nil;\n";

}  // namespace fuzz
}  // namespace thermal_slam

#endif  // THERMAL_SLAM_TESTS_FUZZ_LUA_SANDBOX_H_
