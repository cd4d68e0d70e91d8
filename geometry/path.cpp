#include "geometry/path.h"

#include <algorithm>

namespace rescueplan::geometry {

double length(const PathPiece& piece) {
  return std::visit([](const auto& p) { return length(p); }, piece);
}

double length(const Path& path) {
  double total = 0.0;
  for (const PathPiece& piece : path.pieces) total += length(piece);
  return total;
}

Path reversed(const Path& path) {
  Path result{path.to, path.from, {}};
  result.pieces.reserve(path.pieces.size());
  for (auto it = path.pieces.rbegin(); it != path.pieces.rend(); ++it) {
    if (const auto* segment = std::get_if<Segment>(&*it)) {
      result.pieces.emplace_back(Segment{segment->to, segment->from});
    } else {
      const Arc& arc = std::get<Arc>(*it);
      result.pieces.emplace_back(Arc{arc.center, arc.radius, arc.start_angle + arc.sweep, -arc.sweep});
    }
  }
  return result;
}

}  // namespace rescueplan::geometry
