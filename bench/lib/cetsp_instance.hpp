#pragma once
// Importer for the standard Close-Enough TSP instance files of the literature:
// one row per neighbourhood `x y z radius demand` (whitespace separated), comment
// lines starting with `//`, the depot in a comment `//Depot is X, Y, Z`; a leading
// UTF-8 byte-order mark is skipped. The result
// is a Scenario flown at the instance's own radius (the VLC channel is not used):
//  - service radius = reception radius = the instance radius (every row must have
//    the same radius: the Scenario has one service radius; differing rows are rejected);
//  - planar instances only (every z equal; z is kept as altitude_m, informational);
//  - coordinates are shifted by `offset` so that the depot and all centres lie in
//    [0, D]^2, D = the larger side of their bounding box (lengths are unchanged, and no
//    shortest path needs to leave that box: projecting onto it is non-expansive);
//  - K_up = the number of GUs, so that K_up never delays service; demand is ignored.
#include <istream>
#include <string>

#include "env/scenario.hpp"

namespace uavvlc {

struct CetspInstance {
  Scenario scenario;
  Vec2 offset;       // file coordinates = scenario coordinates + offset
  std::string name;  // file name as given
  double z = 0.0;
};

// Malformed input -> InputError naming the file, line and field.
CetspInstance parse_cetsp_instance(std::istream& in, const std::string& name, double d_max_m);
CetspInstance load_cetsp_instance(const std::string& path, double d_max_m);

}  // namespace uavvlc
