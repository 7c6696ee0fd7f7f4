target_sources(furrow_core PRIVATE
    statistics.h statistics.cpp
    coverage.h coverage.cpp
    time_budget.h time_budget.cpp
    timeline.h timeline.cpp
    objective.h objective.cpp
    envelope.h envelope.cpp
)
