// td3_pendulum: the TD3 engine on Gymnasium's Pendulum-v1 with the TD3 authors' protocol
// (tools/pendulum/pendulum.hpp); prints the whole evaluation curve of each seed as a
// table (step, mean greedy return per seed, mean over seeds), after a "# provenance {...}" line. The reference: TD3 reaches about
// -150 to -200 after 20 to 30 thousand steps.
//   td3_pendulum [--seeds N] [--first-seed S] [--steps T] [--hidden 256,256] [--start-steps S]
//                [--eval-every K]
// While it runs, each evaluation is printed to stderr as "seed S step T return R".
#include <cstdio>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "bench/lib/platform.hpp"
#include "util/text.hpp"
#include "tools/pendulum/pendulum.hpp"

using namespace uavvlc::td3;

namespace {


int run(int argc, char** argv) {
  CLI::App app{"td3_pendulum: the TD3 engine on Pendulum-v1 (TD3 authors' protocol), evaluation curve per seed"};
  PendulumProtocol p;
  int seeds = 3, first_seed = 1;
  std::string hidden = "256,256";
  app.add_option("--seeds", seeds, "seeds 1..N (1 to 100)")->check(CLI::Range(1, 100));
  app.add_option("--first-seed", first_seed, "the seeds are S..S+N-1 (0 to 10^6)")->check(CLI::Range(0, 1000000));
  app.add_option("--steps", p.total_steps, "environment steps (1 to 10^7)")->check(CLI::Range(1LL, 10000000LL));
  app.add_option("--start-steps", p.start_steps, "uniform random warm-up steps (0 to 10^7)")
      ->check(CLI::Range(0LL, 10000000LL));
  app.add_option("--eval-every", p.eval_every, "evaluate every K steps (1 to 10^7)")->check(CLI::Range(1LL, 10000000LL));
  app.add_option("--expl-noise", p.expl_noise, "exploration std in units of the max torque (0 to 10)")
      ->check(CLI::Range(0.0, 10.0));
  app.add_option("--hidden", hidden, "hidden layer widths of actor and critics, e.g. 256,256 (each 1 to 4096)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    p.hidden = uavvlc::parse_layer_widths(hidden, "--hidden");
  } catch (const uavvlc::InputError& e) {
    std::cerr << "td3_pendulum: error: " << e.what() << "\n";
    return 2;
  }
  std::vector<std::vector<PendulumEval>> curves;
  for (int s = first_seed; s < first_seed + seeds; ++s)
    curves.push_back(train_pendulum(p, static_cast<std::uint64_t>(s), [s](const PendulumEval& e) {
      std::fprintf(stderr, "seed %d step %lld return %.1f\n", s, e.step, e.mean_return);
    }));
  // The table's first line says which build made it (docs/json-schema.md#provenance).
  nlohmann::json prov = uavvlc::provenance_json("td3_pendulum");
  prov["run"] = {{"seeds", seeds}, {"first_seed", first_seed}, {"steps", p.total_steps}, {"start_steps", p.start_steps},
                 {"eval_every", p.eval_every}, {"expl_noise", p.expl_noise}, {"hidden", p.hidden}};
  std::printf("# provenance %s\n", prov.dump().c_str());
  std::printf("%8s", "step");
  for (int s = first_seed; s < first_seed + seeds; ++s) std::printf("  seed%-4d", s);
  std::printf("  %9s\n", "mean");
  for (std::size_t k = 0; k < curves[0].size(); ++k) {
    double mean = 0.0;
    std::printf("%8lld", curves[0][k].step);
    for (const auto& c : curves) {
      std::printf("  %8.1f", c[k].mean_return);
      mean += c[k].mean_return / seeds;
    }
    std::printf("  %9.1f\n", mean);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return run(argc, argv); }
