target_sources(furrow_core PRIVATE
    vec2.h
    path_piece.h path_piece.cpp
    convex_polygon.h convex_polygon.cpp
    dubins.h dubins.cpp
)
