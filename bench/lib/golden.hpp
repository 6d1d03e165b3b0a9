#pragma once
// Golden regression documents (tests/golden/): a bench document pinned once and compared
// field by field with a fresh run of the same sweep, so that any change of any result shows.
//
// Comparison rules: integers, booleans, strings and nulls exactly; a number that is a float
// on either side within a relative tolerance (1e-9 by default: only a real change trips it,
// not a last-bit difference of another summation order); a key or array element present on
// one side only is a difference. Wall-clock timings, `config.build` and `provenance` are not pinned.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace uavvlc::golden {

/// One differing field: where (readable: `runs[aco-rrt I=10 h=13.00 seed=1].distance_m`),
/// its pinned value and its new value ("(absent)" when missing on that side).
struct Difference {
  std::string where;
  std::string old_value;
  std::string new_value;
};

struct Tolerance {
  double relative = 1e-9;
  double absolute = 1e-12;  // for values at or near zero
};

/// Every differing field of two documents, in document order.
std::vector<Difference> diff(const nlohmann::json& old_doc, const nlohmann::json& new_doc, const Tolerance& tol = {});

/// A table of at most `max_rows` differences (and how many more there are).
std::string format(const std::vector<Difference>& diffs, std::size_t max_rows = 60);

/// The part of a bench document that is pinned: without timings, `config.build` and `provenance`.
nlohmann::json pinned(const nlohmann::json& document);

/// The facts of `config.build` that decide whether pinned values can be expected to hold
/// bit for bit: compiler, standard library, OMPL, Eigen, build type, flags, target ISA and
/// sanitizers (an ASan + UBSan build rounds differently: measured, TD3's training diverges from
/// the Release values within 20 episodes and cetsp keeps other disks).
nlohmann::json platform_of(const nlohmann::json& build);

}  // namespace uavvlc::golden
