// uavvlc._core: thin pybind11 bindings over env/ (parameters, channel, scenario, Mission,
// replay), the td3 planners' PheromoneEnv and the bench config rules. No rule of the
// simulator is written here: every value comes from the C++ code the suite runs.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>

#include "bench/lib/catalog.hpp"
#include "bench/lib/config.hpp"
#include "bench/lib/platform.hpp"
#include "bench/lib/report.hpp"
#include "bench/lib/score.hpp"
#include "env/channel.hpp"
#include "util/errors.hpp"
#include "env/mission.hpp"
#include "env/params.hpp"
#include "env/scenario.hpp"
#include "planners/registry.hpp"
#include "planners/td3/learning_curve.hpp"
#include "planners/td3/pheromone_env.hpp"
#include "planners/td3/td3_planner.hpp"

namespace py = pybind11;
using namespace uavvlc;
using nlohmann::json;
using td3::VecF;

namespace {

// JSON values cross the boundary as Python objects, converted node by node: doubles stay
// exact, and a NaN reaches the C++ validation (which names its field) instead of a parser.
py::object to_py(const json& j) {
  switch (j.type()) {
    case json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_py(v);
      return d;
    }
    case json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(to_py(v));
      return l;
    }
    case json::value_t::string: return py::str(j.get<std::string>());
    case json::value_t::boolean: return py::bool_(j.get<bool>());
    case json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

json from_py(const py::handle& o) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) return o.cast<std::int64_t>();
  if (py::isinstance<py::float_>(o)) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    json j = json::object();
    for (const auto& [k, v] : o.cast<py::dict>()) j[py::str(k).cast<std::string>()] = from_py(v);
    return j;
  }
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    json j = json::array();
    for (const auto& v : o) j.push_back(from_py(v));
    return j;
  }
  if (py::hasattr(o, "tolist")) return from_py(o.attr("tolist")());  // NumPy arrays and scalars
  throw InputError("cannot convert a Python " + py::str(o.get_type()).cast<std::string>() + " to JSON");
}

py::array_t<double> points_array(const std::vector<Vec2>& pts) {
  py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), static_cast<py::ssize_t>(2)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    m(i, 0) = pts[i].x;
    m(i, 1) = pts[i].y;
  }
  return a;
}

Path path_from_array(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw InputError("path: must be an array of shape (n, 2) (waypoints [x, y] in metres)");
  Path p(static_cast<std::size_t>(a.shape(0)));
  const auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i) p[static_cast<std::size_t>(i)] = {v(i, 0), v(i, 1)};
  return p;
}

py::array_t<float> vec_array(const VecF& v) {
  py::array_t<float> a(v.size());
  std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(float));
  return a;
}

// Parameters as bench_all resolves them: preset, then the overrides (same validation).
EnvParams make_params(const std::string& preset_name, const py::object& overrides) {
  const EnvParams base = preset(preset_name);
  if (overrides.is_none()) return base;
  return apply_overrides(base, from_py(overrides), "env");
}

// The env parameters of a bench config document (--config), as bench_all resolves them.
EnvParams params_from_config(const py::object& config) {
  BenchConfig cfg;
  json c = from_py(config);
  if (c.is_object()) {
    for (const char* k : {"build", "resolved"}) c.erase(k);
    if (c.contains("sweep") && c["sweep"].is_object()) c["sweep"].erase("altitudes_m");
  }
  merge_config(cfg, c);
  finalize(cfg);
  return cfg.env;
}

Scenario scenario_for(const EnvParams& p, long long gu_count, long long seed, const py::object& altitude, bool closed) {
  // The ranges bench_all and `bench_all score` accept, so that every layout made here can be scored.
  if (seed < 1 || seed > 100000) throw InputError("seed = " + std::to_string(seed) + ": must be an integer in [1, 100000]");
  if (gu_count < 1 || gu_count > kMaxGuCount)
    throw InputError("gu_count = " + std::to_string(gu_count) + ": must be an integer in [1, " +
                     std::to_string(kMaxGuCount) + "]");
  const Channel ch(p);
  double h = 0.0;
  if (py::isinstance<py::str>(altitude)) {
    if (altitude.cast<std::string>() != "opt") throw InputError("altitude: must be \"opt\" or an altitude > 0 in metres");
    h = ch.optimal_altitude();
  } else {
    h = altitude.cast<double>();
  }
  Scenario s = make_scenario(ch, static_cast<int>(gu_count), h, static_cast<std::uint64_t>(seed));
  s.closed_tour = closed;
  return s;
}

py::dict slot_dict(const SlotOutcome& o) {
  py::dict d;
  d["moved_m"] = o.moved_m;
  d["refused"] = o.refused;
  d["served_now"] = o.served_now;
  d["complete"] = o.complete;
  return d;
}

py::dict replay_dict(const ReplayResult& r) {
  py::dict d;
  d["served_all"] = r.served_all;
  d["complete"] = r.complete;
  d["served_count"] = r.served_count;
  d["distance_m"] = r.distance_m;
  d["slots"] = r.slots;
  d["refused_moves"] = r.refused_moves;
  d["max_slot_m"] = r.max_slot_m;
  d["path_length_m"] = r.path_length_m;
  d["served_slot"] = py::array_t<int>(r.served_slot.size(), r.served_slot.data());
  d["flown"] = points_array(r.flown);
  return d;
}

template <class F>
py::array_t<bool> gu_mask(const Mission& m, F f) {
  py::array_t<bool> a(m.scenario().gu_count());
  auto w = a.mutable_unchecked<1>();
  for (int i = 0; i < m.scenario().gu_count(); ++i) w(i) = f(m, i);
  return a;
}

// The environment of a td3 planner's parameters (planners.<name>.*), resolved and validated
// by the planner itself, mapped by the planner's own td3::env_options.
std::pair<td3::EnvOptions, json> td3_options(const std::string& planner, const py::object& overrides) {
  auto p = make_planner(planner);
  p->set_params(overrides.is_none() ? json::object() : from_py(overrides));
  return {td3::env_options(*p), p->params()};
}

// PheromoneEnv plus the buffers its API wants (VecF in, VecF out).
struct PyPheromoneEnv {
  PyPheromoneEnv(const Scenario& s, const std::string& planner, const py::object& overrides) {
    auto [o, v] = td3_options(planner, overrides);
    env = std::make_unique<td3::PheromoneEnv>(s, o.reward, o.step_cap, o.encoding);
    params = std::move(v);
  }
  std::unique_ptr<td3::PheromoneEnv> env;
  json params;
  VecF state, next, action = VecF(2);
};

void bind_params(py::module_& m) {
  py::class_<EnvParams>(m, "EnvParams", "The paper's system model parameters (env/params.hpp), validated.")
      .def("to_dict", [](const EnvParams& p) { return to_py(json(p)); })
      .def("__repr__", [](const EnvParams& p) { return "EnvParams(" + json(p).dump() + ")"; })
      .def("__getattr__", [](const EnvParams& p, const std::string& k) {
        const json j = p;
        if (!j.contains(k)) throw py::attribute_error("EnvParams has no field " + k);
        return to_py(j.at(k));
      });
  m.def("preset_names", &preset_names);
  m.def("params", &make_params, py::arg("preset") = "paper-calibrated", py::arg("overrides") = py::none(),
        "Parameters of a preset with overrides {key: value}, validated as bench_all does.");
  m.def("params_from_config", &params_from_config, py::arg("config"),
        "The env parameters of a bench config object (bench_all --config, or an output's `config`).");
  m.def("derived", [](const EnvParams& p) { return to_py(derived_json(Channel(p))); }, py::arg("params"),
        "The `derived` section of a bench document for these parameters.");
  m.def("describe_env_fields", &describe_env_fields);
}

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "GUs, start, altitude and radii of one (seed, I) layout (env/scenario.hpp).")
      .def_property_readonly("gus", [](const Scenario& s) { return points_array(s.gus); })
      .def_property_readonly("start", [](const Scenario& s) { return points_array({s.start}).attr("reshape")(2); })
      .def_readonly("area_m", &Scenario::area_m)
      .def_readonly("altitude_m", &Scenario::altitude_m)
      .def_readonly("service_radius_m", &Scenario::service_radius_m)
      .def_readonly("reception_radius_m", &Scenario::reception_radius_m)
      .def_readonly("d_max_m", &Scenario::d_max_m)
      .def_readonly("K_up", &Scenario::K_up)
      .def_readonly("closed_tour", &Scenario::closed_tour)
      .def_readonly("seed", &Scenario::seed)
      .def_property_readonly("gu_count", &Scenario::gu_count)
      .def("to_dict", [](const Scenario& s) { return to_py(json(s)); });
  m.def("make_scenario", &scenario_for, py::arg("params"), py::arg("gu_count"), py::arg("seed"),
        py::arg("altitude") = "opt", py::arg("closed_tour") = false,
        "The layout bench_all flies for (seed, gu_count) at `altitude` (\"opt\" = Eq. (11)).");
  m.def("replay", [](const Scenario& s, const py::array_t<double, py::array::c_style | py::array::forcecast>& path) {
    return replay_dict(replay(s, path_from_array(path)));
  }, py::arg("scenario"), py::arg("path"), "The judge: flies the (n, 2) waypoints slot by slot (env/mission.hpp).");
}

void bind_mission(py::module_& m) {
  py::class_<Mission>(m, "Mission", "The mission simulator, one slot per step (env/mission.hpp).")
      .def(py::init<const Scenario&>(), py::arg("scenario"))
      .def("reset", &Mission::reset)
      .def("step", [](Mission& ms, double h, double v) { return slot_dict(ms.step(h, v)); }, py::arg("heading_rad"),
           py::arg("speed_fraction"))
      .def("move", [](Mission& ms, double dx, double dy) { return slot_dict(ms.move({dx, dy})); }, py::arg("dx"), py::arg("dy"))
      .def_property_readonly("position", [](const Mission& ms) { return points_array({ms.position()}).attr("reshape")(2); })
      .def_property_readonly("distance_m", &Mission::distance)
      .def_property_readonly("slots", &Mission::slots)
      .def_property_readonly("served_count", &Mission::served_count)
      .def_property_readonly("complete", &Mission::complete)
      .def_property_readonly("waiting", &Mission::waiting)
      .def_property_readonly("refused_moves", &Mission::refused_moves)
      .def_property_readonly("served", [](const Mission& ms) { return gu_mask(ms, [](const Mission& x, int i) { return x.served(i); }); })
      .def_property_readonly("covered", [](const Mission& ms) { return gu_mask(ms, [](const Mission& x, int i) { return x.covered(i); }); });
}

void bind_pheromone_env(py::module_& m) {
  py::class_<PyPheromoneEnv>(m, "PheromoneEnv",
                             "The td3 planners' state and reward (planners/td3/pheromone_env.hpp) on a scenario.")
      .def(py::init<const Scenario&, const std::string&, const py::object&>(), py::arg("scenario"),
           py::arg("planner") = "td3", py::arg("overrides") = py::none())
      .def_property_readonly("state_dim", [](const PyPheromoneEnv& e) { return e.env->state_dim(); })
      .def_property_readonly("params", [](const PyPheromoneEnv& e) { return to_py(e.params); })
      .def("reset", [](PyPheromoneEnv& e, const py::object& start) {
        if (start.is_none()) e.env->reset(e.state);
        else {
          const auto xy = start.cast<std::pair<double, double>>();
          const double d = e.env->mission().scenario().area_m;
          for (const double v : {xy.first, xy.second})
            if (!std::isfinite(v) || v < 0 || v > d)
              throw InputError("start = (" + json(xy.first).dump() + ", " + json(xy.second).dump() +
                               "): must be finite coordinates in [0, " + json(d).dump() + "]");
          e.env->reset(e.state, {xy.first, xy.second});
        }
        return vec_array(e.state);
      }, py::arg("start") = py::none())
      .def("step", [](PyPheromoneEnv& e, const py::array_t<float, py::array::c_style | py::array::forcecast>& a) {
        if (a.size() != 2) throw InputError("action: must hold 2 numbers in [-1, 1]");
        if (!std::isfinite(a.data()[0]) || !std::isfinite(a.data()[1]))  // NaN would fly the mission on NaN
          throw InputError("action = [" + std::to_string(a.data()[0]) + ", " + std::to_string(a.data()[1]) +
                           "]: must be 2 finite numbers in [-1, 1]");
        e.action(0) = a.data()[0];
        e.action(1) = a.data()[1];
        const td3::EnvStep st = e.env->step(e.action, e.next);
        e.state.swap(e.next);
        return py::make_tuple(vec_array(e.state), st.reward, st.terminal, st.truncated, slot_dict(st.slot));
      }, py::arg("action"))
      .def("command", [](const PyPheromoneEnv& e, float a0, float a1) {
        VecF a(2);
        a << a0, a1;
        return e.env->command(a);
      })
      .def_property_readonly("zeta", [](const PyPheromoneEnv& e) { return e.env->zeta(); })
      .def_property_readonly("steps", [](const PyPheromoneEnv& e) { return e.env->steps(); })
      .def_property_readonly("position", [](const PyPheromoneEnv& e) {
        return points_array({e.env->mission().position()}).attr("reshape")(2);
      })
      .def_property_readonly("complete", [](const PyPheromoneEnv& e) { return e.env->mission().complete(); })
      .def_property_readonly("distance_m", [](const PyPheromoneEnv& e) { return e.env->mission().distance(); })
      .def_property_readonly("served_count", [](const PyPheromoneEnv& e) { return e.env->mission().served_count(); })
      .def_property_readonly("served", [](const PyPheromoneEnv& e) {
        return gu_mask(e.env->mission(), [](const Mission& x, int i) { return x.served(i); });
      })
      .def_property_readonly("covered", [](const PyPheromoneEnv& e) {
        return gu_mask(e.env->mission(), [](const Mission& x, int i) { return x.covered(i); });
      });
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "uavvlc: the suite's environment and judge, bound from C++";
  // Translators run last-registered first: the subclass after its base.
  const auto input_error = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<InfeasibleError>(m, "InfeasibleError", input_error.ptr());
  bind_params(m);
  bind_scenario(m);
  bind_mission(m);
  bind_pheromone_env(m);
  m.def("planner_names", &planner_names);
  m.def("param_catalog", [] { return to_py(param_catalog()); },
        "Every declared parameter (env, config, sweep, each planner): name, type, unit, range or choices, default, "
        "meaning; what bench_all --list-planners --json and docs/parameters.md show.");
  m.def("planner_params", [](const std::string& name, const py::object& overrides) {
    auto p = make_planner(name);
    p->set_params(overrides.is_none() ? json::object() : from_py(overrides));
    return to_py(p->params());
  }, py::arg("name"), py::arg("overrides") = py::none(), "A planner's parameters in force (declared defaults + overrides).");
  m.def("analyze_curve", [](const std::vector<double>& ret, const std::vector<int>& len, int window, double band) {
    return to_py(json(td3::analyze_curve(ret, len, window, band)));
  }, py::arg("returns"), py::arg("lengths") = std::vector<int>{}, py::arg("window") = 0, py::arg("band") = 0.05,
        "The td3 planners' learning-curve summary (planners/td3/learning_curve.hpp) of episode returns "
        "(and lengths in slots): convergence_episode, convergence_steps, peak, final_drop, last-quarter cv, ...; "
        "window = 0 is the planners' moving-average window max(10, episodes / 20); band: the planners' 0.05 of the range");
  m.def("provenance", [](const std::string& producer) { return to_py(provenance_json(producer)); },
        py::arg("producer") = "uavvlc (Python)",
        "The provenance of this build of the module (commit, dirty flag, build, libraries, cores, date).");
  m.def("score_paths", [](const py::object& doc, bool record) { return to_py(score_paths(from_py(doc), record)); },
        py::arg("paths_doc"), py::arg("record_paths") = false, "bench_all score on a uavvlc.paths/1 object.");
  m.def("check_paths", [](const py::object& doc) { return check_paths(from_py(doc)); }, py::arg("paths_doc"),
        "The checks bench_all score makes before replaying (ValueError naming the entry and field); the entry count.");
  m.attr("PATHS_SCHEMA") = kPathsSchema;
  m.attr("BENCH_SCHEMA") = kSchema;
}
