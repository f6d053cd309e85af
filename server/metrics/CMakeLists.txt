# The metrics engine, one module per family so that each can be built and tested on its own:
# core (Prediction, per-scene results), marginal (marginal + joint + thesis metrics), sim_agents
# (the Sim Agents per-step features), realism (Sim Agents likelihoods, configs and scene scores),
# waymo_motion (the Waymo motion challenge metrics) and stats (accumulators, bootstrap intervals,
# ID / OoD deltas, subsets).
add_subdirectory(core)
add_subdirectory(sim_agents)
add_subdirectory(marginal)
add_subdirectory(realism)
add_subdirectory(waymo_motion)
add_subdirectory(stats)
