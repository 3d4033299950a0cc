-- large_site driven round and round for the soak benchmark
-- (tests/benchmarks/soak_benchmark.sh): the scenario's whole path (perimeter,
-- figure eight, perimeter; it ends where it starts) repeated LOOP_PASSES times
-- without stopping, so every pass after the first sees the same site again.
-- The recording is cut at --duration_s (the soak uses 7200 s, ~3.6 passes).

include "scenarios/large_site.lua"

local passes = 4
scenario.name = "large_site_loop"
local waypoints = scenario.trajectory.waypoints
local one_pass = #waypoints
for _ = 2, passes do
  -- waypoints[1] == waypoints[one_pass]: the next pass starts at its 2nd.
  for i = 2, one_pass do
    waypoints[#waypoints + 1] = waypoints[i]
  end
end
scenario.duration_s = 2000. * passes

return scenario
