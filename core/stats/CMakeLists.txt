target_sources(furrow_core PRIVATE
    statistics.h statistics.cpp
    coverage.h coverage.cpp
    timeline.h timeline.cpp
)
