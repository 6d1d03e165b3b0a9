#include "geom/geometry.hpp"

namespace uavvlc {

double path_length(const Path& path) {
  double len = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) len += dist(path[k - 1], path[k]);
  return len;
}

}  // namespace uavvlc
