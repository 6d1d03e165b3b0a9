#include "bench/lib/report.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "bench/lib/order_split.hpp"
#include "bench/lib/platform.hpp"
#include "bench/lib/summary_table.hpp"
#include "env/errors.hpp"

namespace uavvlc {

nlohmann::json derived_json(const Channel& ch) {
  const double h = ch.optimal_altitude();
  nlohmann::json h00 = nullptr;
  if (auto v = ch.h00()) h00 = *v;
  return {{"lambertian_order", ch.lambertian_order()},
          {"concentrator_gain", ch.concentrator_gain()},
          {"sigma_w", ch.sigma_w()},
          {"H_th", ch.H_th()},
          {"lambda", ch.lambda()},
          {"h0", ch.h0()},
          {"h00", h00},
          {"h_opt_m", h},
          {"max_serving_altitude_m", ch.max_serving_altitude()},
          {"service_radius_m", ch.service_radius(h)},
          {"reception_radius_m", ch.reception_radius(h)}};
}

nlohmann::json summarize(const nlohmann::json& runs) {
  struct Acc {
    int n = 0, n_served = 0;
    double mean = 0, m2 = 0, time = 0;  // Welford: equal distances give m2 == 0 exactly
    int n_gap = 0;
    double sum_gap = 0;
    nlohmann::json key;
  };
  std::vector<std::string> order;
  std::map<std::string, Acc> acc;
  for (const auto& r : runs) {
    const nlohmann::json key = {r.at("planner"), r.at("gu_count"), r.at("altitude_m")};
    const std::string k = key.dump();
    if (!acc.count(k)) {
      order.push_back(k);
      acc[k].key = key;
    }
    Acc& a = acc[k];
    ++a.n;
    a.time += r.at("plan_time_s").get<double>();
    if (r.contains("gap") && r.at("gap").is_number()) {
      ++a.n_gap;
      a.sum_gap += r.at("gap").get<double>();
    }
    if (r.at("served_all").get<bool>()) {
      const double d = r.at("distance_m").get<double>();
      ++a.n_served;
      const double delta = d - a.mean;
      a.mean += delta / a.n_served;
      a.m2 += delta * (d - a.mean);
    }
  }
  nlohmann::json out = nlohmann::json::array();
  for (const auto& k : order) {
    const Acc& a = acc[k];
    nlohmann::json mean = nullptr, sd = nullptr;
    if (a.n_served > 0) {
      mean = a.mean;
      sd = a.n_served > 1 ? std::sqrt(std::max(0.0, a.m2 / (a.n_served - 1))) : 0.0;
    }
    out.push_back({{"planner", a.key[0]},
                   {"gu_count", a.key[1]},
                   {"altitude_m", a.key[2]},
                   {"n", a.n},
                   {"n_served_all", a.n_served},
                   {"distance_mean_m", mean},
                   {"distance_std_m", sd},
                   {"served_all_rate", static_cast<double>(a.n_served) / a.n},
                   {"plan_time_mean_s", a.time / a.n},
                   {"gap_mean", a.n_gap > 0 ? nlohmann::json(a.sum_gap / a.n_gap) : nlohmann::json(nullptr)},
                   {"n_gap", a.n_gap}});
  }
  return out;
}

nlohmann::json make_document(const BenchConfig& c, const Channel& ch, const std::vector<double>& altitudes,
                             const nlohmann::json& runs) {
  nlohmann::json config = c;
  config["sweep"]["altitudes_m"] = altitudes;
  config["build"] = build_info_json();
  nlohmann::json split_runs = runs;
  annotate_order_split(split_runs);  // best known over the whole document (shards merged)
  nlohmann::json summary = summarize(split_runs);
  add_split_means(split_runs, summary);
  return {{"schema", kSchema}, {"config", config}, {"derived", derived_json(ch)}, {"runs", split_runs},
          {"summary", summary}, {"gap_by_planner", gap_by_planner(split_runs)}};
}

nlohmann::json gap_by_planner(const nlohmann::json& runs) {
  std::map<std::string, std::pair<int, double>> acc;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& r : runs) {
    const auto p = r.at("planner").get<std::string>();
    auto& a = acc[p];
    if (r.contains("gap") && r.at("gap").is_number()) {
      ++a.first;
      a.second += r.at("gap").get<double>();
    }
  }
  for (const auto& [p, a] : acc)
    out[p] = {{"gap_mean", a.first > 0 ? nlohmann::json(a.second / a.first) : nlohmann::json(nullptr)},
              {"n_gap", a.first}};
  return out;
}

namespace {
// One table entry: "mean +- std (served/total)"; a single served run has no spread to show.
std::string table_entry(const nlohmann::json& s) {
  const int served = s.at("n_served_all").get<int>(), n = s.at("n").get<int>();
  std::ostringstream e;
  if (served == 0) {
    e << "served all in 0/" << n << " runs";
    return e.str();
  }
  e << std::fixed << std::setprecision(1) << s.at("distance_mean_m").get<double>();
  if (served > 1) e << " +- " << s.at("distance_std_m").get<double>();
  e << " (" << served << "/" << n << ")";
  return e.str();
}
}  // namespace

std::string paper_table(const nlohmann::json& summary) {
  SummaryTable t;
  t.title = "Total flight distance [m], mean +- std over runs that served every GU (served/total)";
  t.column_width = 24;
  t.cell = [](const nlohmann::json* row) { return row ? table_entry(*row) : std::string("-"); };
  return format_summary_table(summary, t) + split_table(summary);  // split_table: empty without the order split
}

void check_writable(const std::string& path, const std::string& flag) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(flag + " " + path + ": the folder " + dir.string() + " does not exist");
  if (fs::is_directory(p, ec)) throw InputError(flag + " " + path + ": is a folder, not a file");
  if (access(dir.c_str(), W_OK) != 0) throw InputError(flag + " " + path + ": the folder is not writable");
  // access() says yes to root everywhere: try for real with the temp name the write will use.
  const std::string probe = path + ".tmp." + std::to_string(getpid());
  {
    std::ofstream f(probe, std::ios::binary | std::ios::app);
    if (!f) throw InputError(flag + " " + path + ": cannot be written (cannot create " + probe + ")");
  }
  std::remove(probe.c_str());
}

void write_file_atomic(const std::string& path, const std::string& content, const std::string& flag) {
  check_writable(path, flag);
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  // POSIX calls, so that a full disk (ENOSPC at write, or only at fsync/close on some file
  // systems) is seen and named; the previous complete file stays until the rename.
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(flag + " " + path + ": cannot write " + tmp + ": " + std::strerror(errno));
  auto fail = [&](const char* what) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    std::remove(tmp.c_str());
    throw InputError(flag + " " + path + ": " + what + " " + tmp + " failed: " + why + " (the previous " + path +
                     ", if any, is unchanged)");
  };
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("writing");
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) fail("syncing");
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(flag + " " + path + ": closing " + tmp + " failed: " + why);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(flag + " " + path + ": cannot rename " + tmp + " to " + path + ": " + why);
  }
}

}  // namespace uavvlc
