// The geometry core (geom/geometry.hpp, geom/order.hpp, geom/touching.hpp): each routine on
// cases computed by hand.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "geom/geometry.hpp"
#include "geom/order.hpp"
#include "geom/touching.hpp"

namespace uavvlc {
namespace {

using geom::Disk;

TEST(Geom, PathLengthsOpenClosedAndThroughAnOrder) {
  const Path p{{0, 0}, {3, 4}, {3, 0}};
  EXPECT_DOUBLE_EQ(path_length(p), 9.0);  // 5 + 4
  EXPECT_DOUBLE_EQ(path_length(Path{}), 0.0);
  EXPECT_DOUBLE_EQ(path_length(Path{{1, 1}}), 0.0);
  const std::vector<Vec2> pts{{3, 4}, {3, 0}};
  EXPECT_DOUBLE_EQ(path_length({0, 0}, pts, false), 9.0);
  EXPECT_DOUBLE_EQ(path_length({0, 0}, pts, true), 12.0);  // + 3 back to the start
  EXPECT_DOUBLE_EQ(path_length({0, 0}, {}, true), 0.0);
  EXPECT_DOUBLE_EQ(geom::order_length({0, 0}, pts, {1, 0}, false), 7.0);  // 3 + 4
  EXPECT_DOUBLE_EQ(geom::order_length({0, 0}, pts, {1, 0}, true), 12.0);  // + 5
}

TEST(Geom, ClosestPointOfASegmentClampsToItsEnds) {
  double t = -1;
  Vec2 q = geom::closest_on_segment({0, 0}, {10, 0}, {4, 3}, &t);
  EXPECT_EQ(q, (Vec2{4, 0}));
  EXPECT_DOUBLE_EQ(t, 0.4);
  q = geom::closest_on_segment({0, 0}, {10, 0}, {-2, 1}, &t);
  EXPECT_EQ(q, (Vec2{0, 0}));
  EXPECT_DOUBLE_EQ(t, 0.0);
  q = geom::closest_on_segment({0, 0}, {10, 0}, {12, -1}, &t);
  EXPECT_EQ(q, (Vec2{10, 0}));
  EXPECT_DOUBLE_EQ(t, 1.0);
  q = geom::closest_on_segment({2, 2}, {2, 2}, {5, 6}, &t);  // degenerate: the point itself
  EXPECT_EQ(q, (Vec2{2, 2}));
  EXPECT_DOUBLE_EQ(t, 0.0);
  EXPECT_DOUBLE_EQ(geom::segment_distance({0, 0}, {10, 0}, {4, 3}), 3.0);
  EXPECT_DOUBLE_EQ(geom::segment_distance({0, 0}, {10, 0}, {13, 4}), 5.0);
}

TEST(Geom, ClosestPointOfAPolylineIsOnItsNearestSegment) {
  const std::vector<Vec2> v{{0, 0}, {10, 0}, {10, 10}};
  auto at = geom::closest_on_polyline(v, {12, 7});
  EXPECT_EQ(at.segment, 1);
  EXPECT_DOUBLE_EQ(at.t, 0.7);
  EXPECT_EQ(at.point, (Vec2{10, 7}));
  EXPECT_DOUBLE_EQ(at.distance2, 4.0);
  at = geom::closest_on_polyline(v, {11, -1});  // nearest the shared vertex: the first segment
  EXPECT_EQ(at.segment, 0);
  EXPECT_EQ(at.point, (Vec2{10, 0}));
  EXPECT_EQ(geom::closest_on_polyline({{1, 1}}, {0, 0}).segment, -1);  // no segment
}

TEST(Geom, ProjectionOnADiskKeepsInsidePointsAndMovesOthersRadially) {
  const Disk d{{1, 1}, 2};
  EXPECT_EQ(geom::project_to_disk({2, 1}, d), (Vec2{2, 1}));
  const Vec2 p = geom::project_to_disk({1, 6}, d);
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  EXPECT_DOUBLE_EQ(p.y, 3.0);
  const Vec2 q = geom::project_to_disk({4, 5}, d);  // along (3, 4)/5
  EXPECT_NEAR(q.x, 1 + 1.2, 1e-15);
  EXPECT_NEAR(q.y, 1 + 1.6, 1e-15);
}

TEST(Geom, NearestNeighbourOrderTakesTheNearestOpenPointTiesToTheLowerIndex) {
  const std::vector<Vec2> pts{{5, 0}, {1, 0}, {-1, 0}, {2, 0}};
  // From (0, 0): 1 and 2 tie at distance 1 -> 1; then 3 (1 away); then 0 and 2 tie at 3 -> 0; then 2.
  EXPECT_EQ(geom::nearest_neighbour_order({0, 0}, pts), (std::vector<int>{1, 3, 0, 2}));
  EXPECT_EQ(geom::nearest_neighbour_order({0, 0}, pts, {0, 0, 1, 1}), (std::vector<int>{2, 3}));
  EXPECT_EQ(geom::nearest_open({0, 0}, pts, {1, 0, 1, 1}), 2);
  EXPECT_EQ(geom::nearest_open({0, 0}, pts, {0, 0, 0, 0}), -1);
  // Over a cost matrix from node 0, which is not open.
  const std::vector<std::vector<double>> c{{0, 4, 2, 9}, {4, 0, 1, 1}, {2, 7, 0, 3}, {9, 1, 3, 0}};
  EXPECT_EQ(geom::nearest_neighbour_chain(4, 0, [&](int i, int j) { return c[i][j]; }, {0, 1, 1, 1}),
            (std::vector<int>{2, 3, 1}));
}

TEST(Geom, NearestFirstSortsTheKNearestTiesToTheLowerIndex) {
  std::vector<int> idx{4, 3, 2, 1, 0};
  const std::vector<double> key{5, 1, 3, 1, 0};
  geom::nearest_first(idx, 3, [&](int i) { return key[i]; });
  EXPECT_EQ(std::vector<int>(idx.begin(), idx.begin() + 3), (std::vector<int>{4, 1, 3}));
  geom::nearest_first(idx, 99, [&](int i) { return key[i]; });  // k clamped to the size
  EXPECT_EQ(idx, (std::vector<int>{4, 1, 3, 2, 0}));
}

TEST(Geom, TouchingPointsOfTwoDisksInARowLieOnTheStraightLine) {
  // Start (0, 0); disks at (10, 0) and (20, 0), radius 2, open path: the optimum touches the
  // first disk on its near side at (8, 0) and the second at (18, 0): length 18.
  const std::vector<Disk> d{{{20, 0}, 2}, {{10, 0}, 2}};
  const auto t = geom::touch_in_order({0, 0}, d, {1, 0}, false);
  EXPECT_NEAR(t.length, 18.0, 1e-9);
  ASSERT_EQ(t.points.size(), 2u);
  EXPECT_NEAR(t.points.back().x, 18.0, 1e-6);
  EXPECT_EQ(t.order.back(), 0);  // indices into d
  // Closed: to the far disk's near side and back, 2 * 18; the near disk is crossed on the way.
  EXPECT_NEAR(geom::touch_in_order({0, 0}, d, {1, 0}, true).length, 36.0, 1e-9);
  // The dual certificate is a lower bound and tight here.
  const double lb = geom::order_dual_bound({0, 0}, {d[1], d[0]}, t.points, false);
  EXPECT_LE(lb, t.length + 1e-12);
  EXPECT_NEAR(lb, 18.0, 1e-6);
}

TEST(Geom, TwoNeighbourStepIsTheReflectionPointWhenTheSegmentMissesTheDisk) {
  // a = (-4, 3), b = (4, 3), disk at the origin of radius 1: by symmetry the best point is (0, 1).
  const Vec2 p = geom::two_neighbour_step({-4, 3}, {4, 3}, {{0, 0}, 1});
  EXPECT_NEAR(p.x, 0.0, 1e-9);
  EXPECT_NEAR(p.y, 1.0, 1e-9);
  // A segment through the disk: the point on the segment nearest the centre.
  EXPECT_EQ(geom::two_neighbour_step({-4, 0.5}, {4, 0.5}, {{0, 0}, 1}), (Vec2{0, 0.5}));
}

}  // namespace
}  // namespace uavvlc
