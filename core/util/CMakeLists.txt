target_sources(furrow_core PRIVATE expected.h)
