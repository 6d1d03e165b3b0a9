// The one parameter table (util/params.hpp) and what is generated from it: the checks and
// their messages, the suggestion for a mistyped key, bench_all --list-planners (text and
// JSON), --help, the tables of docs/parameters.md and the catalog Python reads.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/lib/catalog.hpp"
#include "bench/lib/config.hpp"
#include "cli_util.hpp"
#include "planners/registry.hpp"
#include "util/errors.hpp"
#include "util/params.hpp"

using namespace uavvlc;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::ThrowsMessage;

namespace {

struct Opts {
  double width_m = 0.5;
  int passes = 3;
  bool loud = false;
};

ParamTable table_of(Opts& o) {
  ParamTable t;
  t.add("width_m", o.width_m, {0.0, 2.0, true}, "how wide", "m");
  t.add("passes", o.passes, {0, 1000}, "how many passes");
  t.add("loud", o.loud, "say so");
  return t;
}

}  // namespace

TEST(ParamTable, ChecksTypeAndRangeNamingTheKey) {
  Opts o;
  const auto t = table_of(o);
  EXPECT_THAT([&] { t.check({{"passes", 1001}}, "x"); },
              ThrowsMessage<InputError>(HasSubstr("x.passes = 1001 is out of range: must be an integer in [0, 1000]")));
  EXPECT_THAT([&] { t.check({{"width_m", 0}}, "x"); },
              ThrowsMessage<InputError>(HasSubstr("x.width_m = 0 is out of range: must be a number in (0.0, 2.0] (m)")));
  EXPECT_THAT([&] { t.check({{"passes", 1.5}}, "x"); },
              ThrowsMessage<InputError>(HasSubstr("x.passes has the wrong type (number): must be an integer in [0, 1000]")));
  EXPECT_THAT([&] { t.check({{"loud", 1}}, "x"); },
              ThrowsMessage<InputError>(HasSubstr("x.loud has the wrong type: must be true or false")));
  EXPECT_THAT([&] { t.check({{"pases", 1}}, "x"); },
              ThrowsMessage<InputError>(HasSubstr("x.pases is not a known parameter; known: width_m, passes, loud; "
                                                  "did you mean x.passes?")));
}

TEST(ParamTable, DefaultsAreTheFieldsAtDeclarationAndAssignWritesOnlyTheGivenKeys) {
  Opts o;
  const auto t = table_of(o);
  EXPECT_EQ(t.defaults(), nlohmann::json({{"width_m", 0.5}, {"passes", 3}, {"loud", false}}));
  t.assign({{"passes", 7}}, "x");
  EXPECT_EQ(o.passes, 7);
  EXPECT_EQ(o.width_m, 0.5);
  EXPECT_EQ(t.values().at("passes"), 7);
  t.reset(nlohmann::json::object(), "x");
  EXPECT_EQ(o.passes, 3);
  EXPECT_THROW(t.assign({{"passes", 7}, {"loud", 2}}, "x"), InputError);
  EXPECT_EQ(o.passes, 3);  // checked in full before any field is written
}

TEST(ParamTable, IntegerRangesArePrintedAsIntegers) {
  Opts o;
  const auto t = table_of(o);
  EXPECT_EQ(allowed_text(*t.find("passes")), "[0, 1000]");
  EXPECT_EQ(allowed_text(*t.find("width_m")), "(0.0, 2.0]");
  EXPECT_EQ(nlohmann::json(*t.find("passes")).at("range"), nlohmann::json({0, 1000}));
}

TEST(ParamTable, SuggestsTheKeyMeant) {
  const std::vector<std::string> known = {"env.C_th_bps_hz", "planners.nn-two-opt.max_passes", "lower_bound"};
  EXPECT_EQ(suggest_key("nn-two-opt.max_passes", known), "planners.nn-two-opt.max_passes");
  EXPECT_EQ(suggest_key("lower_bund", known), "lower_bound");
  EXPECT_EQ(suggest_key("env.C_th", known), "env.C_th_bps_hz");
  EXPECT_EQ(suggest_key("something_else", known), std::nullopt);
}

namespace {

// A planner outside planners.def, registered by the test alone: its one parameter must reach
// every listing with no other edit.
class NnTwoOpt final : public Planner {
 public:
  NnTwoOpt() { declare_param("max_passes", max_passes_, {0, 1000}, "2-opt passes over the tour", "passes"); }
  PlanOutput solve(const Scenario&, std::uint64_t, const TerminationCondition&) override { return {}; }

 private:
  int max_passes_ = 50;
};

struct Registered {
  Registered() { register_planner("nn-two-opt", [] { return std::make_unique<NnTwoOpt>(); }); }
  ~Registered() { unregister_planner("nn-two-opt"); }
};

}  // namespace

TEST(ParamCatalog, ATestOnlyPlannersParameterReachesEveryListing) {
  const Registered reg;
  EXPECT_THAT(planners_listing(), HasSubstr("nn-two-opt\n  max_passes  integer  [0, 1000]  default 50  passes  "
                                            "2-opt passes over the tour\n"));
  const auto j = planners_listing_json().at("nn-two-opt").at(0);
  EXPECT_EQ(j.at("name"), "max_passes");
  EXPECT_EQ(j.at("type"), "integer");
  EXPECT_EQ(j.at("range"), nlohmann::json({0, 1000}));
  EXPECT_EQ(j.at("default"), 50);
  EXPECT_EQ(j.at("unit"), "passes");
  EXPECT_THAT(params_markdown(), HasSubstr("#### `nn-two-opt`\n\n| key | type | unit | range or choices | default | "
                                           "meaning |\n| --- | --- | --- | --- | --- | --- |\n| `max_passes` | integer "
                                           "| passes | [0, 1000] | 50 | 2-opt passes over the tour |\n"));
  EXPECT_EQ(param_catalog().at("planners").at("nn-two-opt").at(0), j);  // uavvlc.param_catalog()
  BenchConfig c;
  merge_config(c, {{"planners", {{"nn-two-opt", {{"max_passes", 7}}}}}});
  EXPECT_EQ(c.planners.at("nn-two-opt").at("max_passes"), 7);
  EXPECT_THAT([&] { merge_config(c, {{"nn-two-opt", {{"max_passes", 0}}}}); },
              ThrowsMessage<InputError>(HasSubstr("config.nn-two-opt is not a known key; known: profile, preset, "
                                                  "record_paths")));
  EXPECT_THAT([&] { merge_config(c, {{"nn-two-opt", {{"max_passes", 0}}}}); },
              ThrowsMessage<InputError>(HasSubstr("did you mean planners.nn-two-opt.max_passes?")));
}

TEST(ParamCatalog, TheCommittedParametersMdHoldsTheGeneratedTables) {
  std::ifstream in(std::string(UAVVLC_SOURCE_DIR) + "/docs/parameters.md");
  std::stringstream doc;
  doc << in.rdbuf();
  EXPECT_EQ(marked_params_block(doc.str()), params_markdown())
      << "docs/parameters.md is out of date: run build/bench_all --write-params-md docs/parameters.md";
}

TEST(ParamCatalog, BenchConfigKeysAreTheTablesAndKeepTheirJson) {
  BenchConfig c;
  const nlohmann::json j = c;
  for (const auto& k : {"profile", "preset", "record_paths", "lower_bound", "bound_nodes", "bound_budget_s",
                        "closed_tour", "order_split", "env", "planners", "sweep"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j.size(), 11u);
  EXPECT_EQ(j.at("sweep").size(), 4u);
  EXPECT_EQ(j.at("bound_nodes"), 3000);
  EXPECT_TRUE(j.at("bound_budget_s").is_number_float());
  EXPECT_THAT([&] { merge_config(c, {{"bound_nodes", -1}}); },
              ThrowsMessage<InputError>(HasSubstr("config.bound_nodes = -1 is out of range: must be an integer in "
                                                  "[0, 100000000]")));
}

TEST(BenchAllListing, SetSuggestsTheFullKeyAndExitsTwo) {
  const auto r = uavvlc::testing::run_bench_all("--set scan.margin=0.1 --planners scan --seeds 1 --gu-counts 5");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("config.scan is not a known key"));
  EXPECT_THAT(r.output, HasSubstr("did you mean planners.scan.margin?"));
}

TEST(BenchAllListing, ListPlannersJsonIsTheCatalog) {
  const auto r = uavvlc::testing::run_bench_all("--list-planners --json");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(r.output), planners_listing_json());
  const auto text = uavvlc::testing::run_bench_all("--list-planners");
  EXPECT_THAT(text.output, HasSubstr("  margin "));
  EXPECT_THAT(text.output, Not(HasSubstr("[1.0, ")));  // integer ranges as integers
}

TEST(BenchAllListing, HelpListsTheSubcommandsAndTheEnvironment) {
  const auto r = uavvlc::testing::run_bench_all("--help");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("bench_all merge OUT IN..."));
  EXPECT_THAT(r.output, HasSubstr("bench_all score PATHS"));
  for (const auto& p : env_param_infos()) EXPECT_THAT(r.output, HasSubstr("  " + p.name + " ")) << p.name;
  EXPECT_THAT(r.output, HasSubstr("N in [1, 100000] (default 3)"));
}

TEST(BenchAllListing, WriteParamsMdRewritesOnlyTheMarkedPart) {
  const auto printed = uavvlc::testing::run_bench_all("--print-params-md");
  ASSERT_EQ(printed.code, 0) << printed.output;
  EXPECT_EQ(printed.output, params_markdown());
  const auto file = std::filesystem::temp_directory_path() / ("uavvlc_params_md_" + std::to_string(::getpid()) + ".md");
  std::ofstream(file) << "# before\n" << kParamsBegin << "\nstale\n" << kParamsEnd << "\nafter\n";
  ASSERT_EQ(uavvlc::testing::run_bench_all("--write-params-md " + file.string()).code, 0);
  std::stringstream text;
  text << std::ifstream(file).rdbuf();
  EXPECT_EQ(text.str(), std::string("# before\n") + kParamsBegin + "\n" + params_markdown() + kParamsEnd + "\nafter\n");
  std::ofstream(file) << "no markers\n";
  const auto r = uavvlc::testing::run_bench_all("--write-params-md " + file.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.output, HasSubstr("lacks the markers"));
  std::filesystem::remove(file);
  EXPECT_EQ(uavvlc::testing::run_bench_all("--json").code, 2);  // only with --list-planners
}
