#pragma once
// Geometry of the contact of two overlapping convex polygons (paper §2,
// Fig. 1a; the Tillemans–Herrmann construction): the overlap polygon, its
// area A_p and centroid (where the force acts), the contact line through the
// two points where the boundaries cross, and the unit normal n perpendicular
// to that line, pointing from particle i into particle j.
//
// Degenerate configurations are handled explicitly:
//  * an edge of the overlap that lies on both boundaries (flat-on-flat
//    contact, a vertex on an edge) makes the crossing point ambiguous; the
//    crossing is placed at the middle of that shared run, which gives the
//    face normal for two aligned faces;
//  * more than two crossings (round-off): the two farthest apart are used;
//  * fewer than two (one polygon inside the other, or an overlap so thin that
//    round-off cannot tell the boundaries apart): n falls back to the unit
//    vector between the centres (or +x if they coincide). `from_crossings`
//    tells which construction was used.
#include "libdem/geometry/vec2.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace dem {

struct OverlapGeometry {
  double area = 0.0;     // A_p, m² (per unit thickness)
  Vec2 centroid;         // point of action of the contact force
  Vec2 normal{1.0, 0.0}; // unit, from i to j
  Vec2 line_start, line_end; // the two boundary crossings
  double line_length = 0.0;  // |line_end − line_start|, m
  bool from_crossings = false;
};

// Reused buffers; one per thread.
struct OverlapScratch {
  std::vector<Vec2> poly, tmp, crossings;
  std::vector<std::uint8_t> label;
};

// An edge of a or b (numbered a's first, then b's) whose line separates the
// two convex counter-clockwise polygons by more than 1e-9 of the edge's
// length, or -1 if there is none. The edge `hint` (a previous answer, or -1)
// is tried first: for a pair that stays apart it is usually still the
// separating one, so the test costs one edge against the other polygon's
// vertices. The margin is far above the round-off of the clipping, so a pair
// it separates is one that overlap_geometry() would also find apart.
int separating_edge(std::span<const Vec2> a, std::span<const Vec2> b, int hint);

// Computes the overlap of polygons a (particle i, centre ca) and b (particle
// j, centre cb), both convex and counter-clockwise. Returns false if they do
// not overlap with positive area; `g` is then untouched.
bool overlap_geometry(std::span<const Vec2> a, std::span<const Vec2> b, Vec2 ca, Vec2 cb, OverlapScratch& s,
                      OverlapGeometry& g);

} // namespace dem
