include "scenarios/missing_defaults.lua"
return SCENARIO
