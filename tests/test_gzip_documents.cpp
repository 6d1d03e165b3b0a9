// Compressed documents (util/gzip.hpp): the large committed documents are stored as
// FILE.json.gz, and bench_all reads them wherever it reads a document.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include "bench/lib/runner.hpp"  // strip_timings
#include "cli_util.hpp"
#include "util/errors.hpp"
#include "util/gzip.hpp"

namespace fs = std::filesystem;
using namespace uavvlc;
using namespace uavvlc::testing;

namespace {

void gzip_file(const fs::path& in, const fs::path& out) {
  const std::string text = slurp(in);
  gzFile f = gzopen(out.string().c_str(), "wb9");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(gzwrite(f, text.data(), static_cast<unsigned>(text.size())), static_cast<int>(text.size()));
  ASSERT_EQ(gzclose(f), Z_OK);
}

const std::string kTiny = "--planners scan --gu-counts 6 --seeds 2 --quiet --set lower_bound=false";

}  // namespace

TEST(GzipDocuments, ReadAsThePlainFile) {
  const auto dir = temp_dir("gzip_read");
  write_text(dir / "a.json", R"({"x": [1, 2, 3]})");
  gzip_file(dir / "a.json", dir / "a.json.gz");
  EXPECT_EQ(read_file_maybe_gzip((dir / "a.json.gz").string(), "t"), slurp(dir / "a.json"));
  EXPECT_EQ(read_file_maybe_gzip((dir / "a.json").string(), "t"), slurp(dir / "a.json"));  // plain stays plain
  std::string damaged = slurp(dir / "a.json.gz");
  damaged.resize(damaged.size() / 2);
  write_text(dir / "d.json.gz", damaged);
  EXPECT_THAT([&] { (void)read_file_maybe_gzip((dir / "d.json.gz").string(), "--config"); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("cannot be read")));
  fs::remove_all(dir);
}

TEST(GzipDocuments, MergeAndConfigTakeCompressedDocuments) {
  const auto dir = temp_dir("gzip_merge");
  for (int k = 1; k <= 2; ++k) {
    const auto f = dir / ("s" + std::to_string(k) + ".json");
    ASSERT_EQ(run_bench_all(kTiny + " --shard " + std::to_string(k) + "/2 --out " + f.string()).code, 0);
    gzip_file(f, f.string() + ".gz");
  }
  const auto m = run_bench_all("merge --quiet " + (dir / "m.json").string() + " " + (dir / "s1.json.gz").string() + " " +
                               (dir / "s2.json.gz").string());
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_EQ(read_json(dir / "m.json")["runs"].size(), 2u);
  gzip_file(dir / "m.json", dir / "m.json.gz");
  const auto c = run_bench_all("--config " + (dir / "m.json.gz").string() + " --quiet --out " + (dir / "c.json").string());
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_EQ(strip_timings(read_json(dir / "c.json")["runs"]), strip_timings(read_json(dir / "m.json")["runs"]));
  fs::remove_all(dir);
}
