#pragma once
// Clearance queries on a plain disc list (no index): distances to disc boundaries, and the exact
// "does not enter" predicate. ObstacleField answers the same questions through a spatial index.

#include <span>

#include "geometry/point.h"

namespace rescueplan::geometry {

// The Euclidean distance from p to the closed segment [a, b].
double distance_to_segment(Point p, Point a, Point b);

// The closed segment [a, b] does not enter the open interior of any disc (touching is clear). Exact:
// decided with CGAL's filtered predicates, comparing the squared centre-to-segment distance with r^2.
bool segment_is_clear(Point a, Point b, std::span<const Disc> discs);

// The smallest (distance from the centre to the segment - radius) over the discs: the gap to the nearest
// disc boundary, negative when the segment enters a disc. +infinity without discs. Floating point.
double segment_clearance(Point a, Point b, std::span<const Disc> discs);

// The same over every segment of a polyline (a single point is a degenerate segment).
double polyline_clearance(std::span<const Point> polyline, std::span<const Disc> discs);

}  // namespace rescueplan::geometry
