target_sources(furrow_core PRIVATE
    vec2.h
    path_piece.h path_piece.cpp
    piece_distance.h piece_distance.cpp
    convex_polygon.h convex_polygon.cpp
    dubins.h dubins.cpp
    implement_track.h implement_track.cpp
    decomposition.h decomposition.cpp
)
