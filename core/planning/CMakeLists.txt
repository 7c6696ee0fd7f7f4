target_sources(furrow_core PRIVATE
    plan.h
    headland_loops.h headland_loops.cpp
    zones.h zones.cpp
    transitions.h transitions.cpp
    planner.h planner.cpp
)
