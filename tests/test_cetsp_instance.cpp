// The CETSP instance importer (hand-made files in the standard format under
// tests/data/: the literature's files are not shipped) and bench_all --instance,
// plus the lower_bound_m / gap fields of every run.
#include <gtest/gtest.h>

#include <sstream>

#include "bench/lib/cetsp_instance.hpp"
#include "util/errors.hpp"
#include "tests/cli_util.hpp"

using namespace uavvlc;
using namespace uavvlc::testing;
namespace fs = std::filesystem;

static std::string data(const std::string& f) { return std::string(UAVVLC_SOURCE_DIR) + "/tests/data/" + f; }

static std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_cetsp_instance(in, "t.txt", 2.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CetspInstance, ParsesTheStandardFormat) {
  const auto inst = load_cetsp_instance(data("cetsp_random12.txt"), 2.0);
  const Scenario& s = inst.scenario;
  EXPECT_EQ(s.gu_count(), 12);
  EXPECT_EQ(s.service_radius_m, 7.0);
  EXPECT_EQ(s.K_up, 12);
  // Shifted into [0, D]^2: file = scenario + offset.
  EXPECT_DOUBLE_EQ(inst.offset.x, -30.1);
  EXPECT_DOUBLE_EQ(inst.offset.y, -33.3);
  EXPECT_NEAR(s.start.x + inst.offset.x, 0.0, 1e-12);
  EXPECT_NEAR(s.gus[0].x + inst.offset.x, -12.5, 1e-12);
  for (const auto& g : s.gus) {
    EXPECT_GE(g.x, 0.0);
    EXPECT_LE(g.x, s.area_m);
    EXPECT_GE(g.y, 0.0);
    EXPECT_LE(g.y, s.area_m);
  }
}

TEST(CetspInstance, MalformedInputNamesLineAndField) {
  const std::string depot = "//Depot is 0, 0, 0\n";
  EXPECT_NE(error_of("1 2 0 3\n" + depot).find("line 1: expected 5 fields"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 abc 1\n" + depot).find("line 1: field radius = \"abc\""), std::string::npos);
  EXPECT_NE(error_of("// c\n1 2 0 -1 1\n" + depot).find("line 2: radius = -1 is out of range"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 1 -3\n" + depot).find("demand"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 1 1\n").find("no depot"), std::string::npos);
  EXPECT_NE(error_of(depot).find("no rows"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 1 1\n3 4 0 2 1\n" + depot).find("line 2: radius = 2 differs"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 1 1\n3 4 5 1 1\n" + depot).find("line 2: z = 5 differs"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 1 1\n//Depot is 1, x, 0\n").find("line 2: depot y"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 1 1\n//Depot is 1, 2\n").find("line 2: depot must be"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 1 1\n" + depot + depot).find("second depot"), std::string::npos);
  EXPECT_EQ(error_of("1 2 0 1 1\n" + depot), "");
  // Found by fuzz_instance: spans beyond the env's area range overflowed the replay's slot count.
  EXPECT_NE(error_of("1e308 1e308 0 1 1\n//Depot is 1e308, -1e308, 0\n").find("span"), std::string::npos);
  EXPECT_NE(error_of("2e6 0 0 1 1\n" + depot).find("at most 1e6 m"), std::string::npos);
  EXPECT_NE(error_of("1 2 0 1e7 1\n" + depot).find("radius"), std::string::npos);
}

TEST(CetspInstance, AUtf8ByteOrderMarkIsSkippedAndOtherLeadingBytesAreNamed) {
  const std::string body = "1 2 0 1 1\n5 2 0 1 1\n//Depot is 0, 0, 0\n";
  std::istringstream plain(body), bom("\xEF\xBB\xBF" + body);
  const auto a = parse_cetsp_instance(plain, "t.txt", 2.0), b = parse_cetsp_instance(bom, "t.txt", 2.0);
  EXPECT_EQ(a.scenario.gus, b.scenario.gus);
  EXPECT_EQ(b.scenario.gu_count(), 2);
  // A UTF-16 byte-order mark (FF FE) is not UTF-8: named, not "expected 5 fields".
  const std::string e = error_of("\xFF\xFE" + body);
  EXPECT_NE(e.find("line 1"), std::string::npos) << e;
  EXPECT_NE(e.find("byte-order mark"), std::string::npos) << e;
}

TEST(CetspInstance, SeveralFilesGiveOneDocumentEachWithTheExcessOverTheBestKnown) {
  const auto dir = temp_dir("cetsp_multi");
  const auto out = dir / "m.json";
  auto r = run_bench_all("--instance " + data("cetsp_line5.txt") + " " + data("cetsp_circle6.txt") +
                         " --closed-tour --planners cetsp --seeds 1 --best-known 96,150 --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("excess"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("best-known closed tour: 150"), std::string::npos) << r.output;
  const auto line = read_json(dir / "m.cetsp_line5.json"), circle = read_json(dir / "m.cetsp_circle6.json");
  EXPECT_EQ(line.at("instance").at("best_known_m").get<double>(), 96.0);
  EXPECT_NEAR(circle.at("runs")[0].at("best_known_excess").get<double>(), 0.0, 2e-4);
  EXPECT_FALSE(fs::exists(out));
  // One value for two files: exit 2, the option named, nothing run.
  const auto out2 = dir / "n.json";
  r = run_bench_all("--instance " + data("cetsp_line5.txt") + " " + data("cetsp_circle6.txt") +
                    " --best-known 96 --quiet --out " + out2.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--best-known"), std::string::npos) << r.output;
  r = run_bench_all("--instance " + data("cetsp_line5.txt") + " --best-known -3 --quiet --out " + out2.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("must be a finite length > 0"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "n.cetsp_line5.json"));
  EXPECT_FALSE(fs::exists(out2));
  fs::remove_all(dir);
}

TEST(CetspInstance, BenchAllRunsAnInstanceWithGap) {
  const auto dir = temp_dir("cetsp_instance");
  const auto out = dir / "i.json";
  auto r = run_bench_all("--instance " + data("cetsp_line5.txt") + " --planners cetsp --seeds 1 --quiet --out " +
                         out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("lower bound"), std::string::npos) << r.output;
  auto doc = read_json(out);
  ASSERT_EQ(doc.at("runs").size(), 1u);
  const auto& run = doc["runs"][0];
  EXPECT_NEAR(run.at("distance_m").get<double>(), 48.0, 1e-3);
  EXPECT_NEAR(run.at("lower_bound_m").get<double>(), 48.0, 1e-6);
  EXPECT_LT(run.at("gap").get<double>(), 1e-4);
  EXPECT_TRUE(doc.at("gap_by_planner").contains("cetsp"));
  // Closed tour on the hexagon: optimum 150.
  r = run_bench_all("--instance " + data("cetsp_circle6.txt") + " --closed-tour --planners cetsp --seeds 1 --quiet --out " +
                    out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  doc = read_json(out);
  EXPECT_TRUE(doc["runs"][0]["served_all"].get<bool>());
  EXPECT_NEAR(doc["runs"][0]["distance_m"].get<double>(), 150.0, 0.02);
  EXPECT_LE(doc["runs"][0]["lower_bound_m"].get<double>(), 150.0 + 1e-9);
  EXPECT_TRUE(doc["config"]["closed_tour"].get<bool>());
  // Bad file: exit 2, the line named, nothing written.
  const auto bad = dir / "bad.txt";
  write_text(bad, "1 2 0 1\n//Depot is 0, 0, 0\n");
  const auto out2 = dir / "none.json";
  r = run_bench_all("--instance " + bad.string() + " --quiet --out " + out2.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("line 1"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out2));
  r = run_bench_all("--instance " + (dir / "missing.txt").string() + " --quiet --out " + out2.string());
  EXPECT_EQ(r.code, 2) << r.output;
  fs::remove_all(dir);
}

TEST(CetspInstance, EverySweepRunHasLowerBoundAndGap) {
  const auto dir = temp_dir("cetsp_gap");
  const auto out = dir / "g.json";
  const auto r = run_bench_all("--planners scan,cetsp --gu-counts 10 --seeds 2 --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto doc = read_json(out);
  for (const auto& run : doc.at("runs")) {
    ASSERT_TRUE(run.contains("lower_bound_m"));
    ASSERT_TRUE(run.at("gap").is_number());
    EXPECT_GE(run["gap"].get<double>(), -1e-9);
    EXPECT_LE(run["lower_bound_m"].get<double>(), run["distance_m"].get<double>());
  }
  for (const auto& s : doc.at("summary")) EXPECT_TRUE(s.at("gap_mean").is_number());
  EXPECT_LT(doc["gap_by_planner"]["cetsp"]["gap_mean"].get<double>(),
            doc["gap_by_planner"]["scan"]["gap_mean"].get<double>());
  fs::remove_all(dir);
}
