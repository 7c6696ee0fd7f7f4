target_sources(furrow_core PRIVATE
    plan.h
    planner.h planner.cpp
    direction_search.h direction_search.cpp
    plan_building.h plan_building.cpp
    headland_loops.h headland_loops.cpp
    loop_driving.h loop_driving.cpp
    corner_choice.h corner_choice.cpp
    pass_lines.h pass_lines.cpp
    pass_end_choice.h pass_end_choice.cpp
    zones.h zones.cpp
    transitions.h transitions.cpp
    cell_planner.h cell_planner.cpp
    scenarios.h scenarios.cpp
    shieh_tables.h shieh_tables.cpp
    batch.h batch.cpp
)
# batch.cpp plans in worker threads.
find_package(Threads REQUIRED)
target_link_libraries(furrow_core PRIVATE Threads::Threads)
