// The golden regression net: every planner's results on a small fixed sweep, pinned in
// tests/golden/ and compared field by field (bench/lib/golden.hpp) with a fresh run, so a
// refactor, a faster kernel or a new library version cannot change a result unnoticed.
// After an intended change: `bash tools/bless_golden.sh` prints the differences it accepts
// and rewrites the files; commit them with the change and say why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <set>

#include "bench/lib/golden.hpp"
#include "bench/lib/platform.hpp"
#include "planners/registry.hpp"
#include "tests/cli_util.hpp"

using namespace uavvlc;
using namespace uavvlc::testing;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const fs::path kGoldenDir = fs::path(UAVVLC_SOURCE_DIR) / "tests" / "golden";

struct Sweep {
  std::string name;
  std::vector<std::string> args;
};

std::vector<Sweep> load_sweeps() {
  std::vector<Sweep> out;
  const json spec = read_json(kGoldenDir / "sweeps.json");
  for (const auto& [name, args] : spec.at("sweeps").items()) out.push_back({name, args.get<std::vector<std::string>>()});
  return out;
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : " ") + a;
  return s;
}

bool blessing() {
  const char* v = std::getenv("UAVVLC_BLESS_GOLDEN");
  return v && std::string(v) == "1";
}

json run_sweep(const Sweep& sw) {
  const auto dir = temp_dir("golden_" + sw.name);
  const auto out = dir / "doc.json";
  const auto r = run_bench_all(joined(sw.args) + " --threads 2 --quiet --out " + out.string());
  EXPECT_EQ(r.code, 0) << r.output;
  json doc = r.code == 0 ? read_json(out) : json(nullptr);
  fs::remove_all(dir);
  return doc;
}

void bless(const Sweep& sw, const json& doc, const fs::path& file) {
  if (fs::exists(file)) {
    const auto diffs = golden::diff(read_json(file).at("document"), golden::pinned(doc));
    std::cout << "[" << sw.name << "] accepting: " << golden::format(diffs, 200);
  } else {
    std::cout << "[" << sw.name << "] new golden file\n";
  }
  const json g = {{"schema", "uavvlc.golden/1"},
                  {"args", sw.args},
                  {"platform", golden::platform_of(doc.at("config").at("build"))},
                  {"document", golden::pinned(doc)}};
  std::ofstream(file) << g.dump(1) << "\n";
}

// gtest prints a failing parameter: name it instead of dumping its bytes.
void PrintTo(const Sweep& sw, std::ostream* os) { *os << sw.name; }

class GoldenSweep : public ::testing::TestWithParam<Sweep> {};

}  // namespace

TEST_P(GoldenSweep, ReproducesItsPinnedDocument) {
  const Sweep& sw = GetParam();
  const fs::path file = kGoldenDir / (sw.name + ".json");
  // bench_all links the same build_info_json() as this test: its platform is known before the
  // sweep runs, so a build on another platform skips without spending the sweep's time.
  const json here = golden::platform_of(build_info_json());
  json golden;
  if (!blessing()) {
    ASSERT_TRUE(fs::exists(file)) << file << " is missing: create it with bash tools/bless_golden.sh";
    golden = read_json(file);
    ASSERT_EQ(golden.at("args"), json(sw.args))
        << "the sweep changed in sweeps.json: re-bless with bash tools/bless_golden.sh";
    if (golden.at("platform") != here)
      GTEST_SKIP() << "different platform: pinned on " << golden.at("platform").dump() << ", this build is "
                   << here.dump() << " (OMPL's simplifier draws through the standard library's distributions and "
                   << "the compiler may contract floating-point operations differently, so results are pinned "
                   << "for one platform only; bash tools/bless_golden.sh pins this one)";
  }
  const json doc = run_sweep(sw);
  ASSERT_TRUE(doc.is_object());
  ASSERT_EQ(golden::platform_of(doc.at("config").at("build")), here) << "bench_all was built for another platform";
  if (blessing()) return bless(sw, doc, file);
  std::cout << "[golden] " << sw.name << ": compared against the document pinned on " << golden.at("platform").dump()
            << "\n";
  const auto diffs = golden::diff(golden.at("document"), golden::pinned(doc));
  EXPECT_TRUE(diffs.empty()) << golden::format(diffs)
                             << "If the change is intended: bash tools/bless_golden.sh, commit tests/golden/ "
                                "in the same commit and say why in its message.";
}

INSTANTIATE_TEST_SUITE_P(Sweeps, GoldenSweep, ::testing::ValuesIn(load_sweeps()),
                         [](const auto& info) { return info.param.name; });

TEST(Golden, EveryRegisteredPlannerIsPinned) {
  std::set<std::string> pinned;
  for (const auto& sw : load_sweeps())
    for (std::size_t i = 0; i + 1 < sw.args.size(); ++i)
      if (sw.args[i] == "--planners") {
        std::stringstream list(sw.args[i + 1]);
        for (std::string name; std::getline(list, name, ',');) pinned.insert(name);
      }
  for (const auto& name : planner_names())
    EXPECT_TRUE(pinned.count(name)) << name << " is registered but in no golden sweep (tests/golden/sweeps.json)";
}

TEST(GoldenDiff, EqualDocumentsHaveNoDifference) {
  const json a = {{"runs", {{{"planner", "scan"}, {"gu_count", 10}, {"distance_m", 449.5}}}}};
  EXPECT_TRUE(golden::diff(a, a).empty());
}

TEST(GoldenDiff, FloatsWithinTheToleranceAreEqualAndBeyondItDiffer) {
  const json a = {{"d", 203.1}}, near = {{"d", 203.1 * (1 + 1e-12)}}, far = {{"d", 203.1 * (1 + 1e-7)}};
  EXPECT_TRUE(golden::diff(a, near).empty());
  ASSERT_EQ(golden::diff(a, far).size(), 1u);
  EXPECT_EQ(golden::diff(a, far)[0].where, "d");
}

TEST(GoldenDiff, IntegersBooleansAndStringsMustBeExact) {
  const json a = {{"slots", 100}, {"served_all", true}, {"status", "exact"}};
  const json b = {{"slots", 101}, {"served_all", false}, {"status", "approximate"}};
  EXPECT_EQ(golden::diff(a, b).size(), 3u);
  EXPECT_EQ(golden::diff(json{{"n", 1}}, json{{"n", 1.0}}).size(), 0u);  // same number, other JSON type
}

TEST(GoldenDiff, NamesTheCellAndTheFieldOfADifferingRun) {
  const json a = {{"runs", {{{"planner", "aco-rrt"}, {"gu_count", 10}, {"altitude_m", 13.0}, {"seed", 1},
                             {"distance_m", 203.1}}}}};
  json b = a;
  b["runs"][0]["distance_m"] = 204.0;
  const auto d = golden::diff(a, b);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where, "runs[aco-rrt I=10 h=13.00 seed=1].distance_m");
  EXPECT_EQ(d[0].old_value, "203.09999999999999");
  EXPECT_EQ(d[0].new_value, "204");
  EXPECT_THAT(golden::format(d), ::testing::HasSubstr("runs[aco-rrt I=10 h=13.00 seed=1].distance_m: 203.09"));
}

TEST(GoldenDiff, AddedAndRemovedFieldsAndRunsAreDifferences) {
  const json a = {{"runs", {{{"planner", "scan"}, {"x", 1}}}}};
  const json b = {{"runs", {{{"planner", "scan"}, {"y", 1}}, {{"planner", "cetsp"}}}}};
  const auto d = golden::diff(a, b);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].where, "runs[scan].x");
  EXPECT_EQ(d[0].new_value, "(absent)");
  EXPECT_EQ(d[1].where, "runs[scan].y");
  EXPECT_EQ(d[2].where, "runs[cetsp]");
}

TEST(GoldenDiff, ARunAddedBeforeOthersIsOneAddedRowNotAShiftOfEveryRow) {
  const json scan = {{"planner", "scan"}, {"gu_count", 10}, {"seed", 1}, {"distance_m", 449.5}};
  const json cetsp = {{"planner", "cetsp"}, {"gu_count", 10}, {"seed", 1}, {"distance_m", 172.5}};
  const json raw = {{"planner", "aco-rrt-raw"}, {"gu_count", 10}, {"seed", 1}, {"distance_m", 240.0}};
  const auto d = golden::diff(json{{"runs", {scan, cetsp}}}, json{{"runs", {raw, scan, cetsp}}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].where, "runs[aco-rrt-raw I=10 seed=1]");
  EXPECT_EQ(d[0].old_value, "(absent)");
}

TEST(GoldenDiff, PlatformsDifferByTargetVectorWidthAndSanitizers) {
  const json build = {{"compiler", "GNU 12.2.0"}, {"march", "znver3"}, {"vector_isa", "avx2+fma"}, {"sanitized", false}};
  json asan = build, other = build, wider = build;
  asan["sanitized"] = true;
  other["march"] = "x86-64";
  wider["vector_isa"] = "avx512f+fma";  // one -march=native name, another machine
  EXPECT_NE(golden::platform_of(build), golden::platform_of(asan));
  EXPECT_NE(golden::platform_of(build), golden::platform_of(other));
  EXPECT_NE(golden::platform_of(build), golden::platform_of(wider));
  EXPECT_EQ(golden::platform_of(build), golden::platform_of(build));
}

TEST(GoldenDiff, PinnedDocumentsDropTimingsAndTheBuild) {
  const json doc = {{"config", {{"build", {{"compiler", "GNU"}}}, {"seed", 1}}}, {"runs", {{{"plan_time_s", 0.5}}}}};
  EXPECT_EQ(golden::pinned(doc), json({{"config", {{"seed", 1}}}, {"runs", {json::object()}}}));
}
