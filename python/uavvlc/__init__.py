"""uavvlc from Python: the suite's parameters, scenarios, mission simulator (the judge), the td3
planners' pheromone environment and `bench_all score`, all bound from the C++ code (module
_core). Nothing here re-implements a rule of the simulator.

    import uavvlc
    p = uavvlc.params()                         # preset "paper-calibrated", validated
    sc = uavvlc.make_scenario(p, 10, seed=1)    # the layout bench_all flies for (seed 1, I = 10)
    run = uavvlc.replay(sc, waypoints)          # served_all, distance_m, slots, ...
"""
from uavvlc._core import (BENCH_SCHEMA, PATHS_SCHEMA, EnvParams, InfeasibleError, InputError, Mission,
                          PheromoneEnv, Scenario, analyze_curve, derived, describe_env_fields, make_scenario, param_catalog,
                          params, params_from_config, planner_names, planner_params, preset_names, provenance, replay,
                          score_paths)
from uavvlc.paths import path_entry, paths_document, score, write_paths

__all__ = ["BENCH_SCHEMA", "PATHS_SCHEMA", "EnvParams", "InfeasibleError", "InputError", "Mission", "PheromoneEnv",
           "Scenario", "analyze_curve", "derived", "describe_env_fields", "make_scenario", "param_catalog", "params",
           "params_from_config",
           "planner_names", "planner_params", "preset_names", "provenance", "replay", "score_paths", "path_entry",
           "paths_document", "score", "write_paths"]
