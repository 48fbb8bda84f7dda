// Thesis Table 5.1 end to end with motions (docs/results.md): every case study
// and clutter scene x {manipulation, naive} x {RRTConnect, KPIECE1} x seeds,
// each run `ltlmp plan`'s defaults in-process, each plan checked by
// planner::validate (what `ltlmp validate` runs), one JSON line per run:
//
//   table51_e2e [--seeds N] [--filter SUBSTRING]... [--out FILE]   (default: 50, all, stdout)
//               [--planners LIST] [--abstractions LIST] [--reuse LIST] [--roadmap-samples N]
//
// LISTs are comma-separated: planners (default RRTConnect,KPIECE1),
// abstractions (default manipulation,naive), reuse (OmplOptions::reuse,
// default fresh; "fresh,roadmap" measures both in one process, docs/results.md
// "Reuse across queries"). --filter may be given several times (a run matches any) and
// matches "SCENE TASK ABSTRACTION PLANNER REUSE". Within a (scene,
// abstraction) the configurations alternate seed by seed, so that a load
// change on the machine falls on all of them alike.
//
// Per run: status, valid, T_task, T_motion, wall time, iterations, queries,
// guide cost and steps, joint-space path length (sum of Euclidean joint
// steps over every motion) and end-effector distance (tool travel along the
// motions, edges cut at 0.01 rad).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fmt/core.h>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <ltlmp/motion/ompl_backend.hpp>
#include <ltlmp/motion/world.hpp>
#include <ltlmp/planner/synergistic.hpp>
#include <ltlmp/planner/validate.hpp>
#include <ltlmp/scene/load.hpp>

namespace {

struct Row {
  std::string scene, file, task;
};

const std::vector<Row> kRows = {
    {"Baxter", "baxter.yaml", "phi4"},         {"PR2-1", "pr2_1.yaml", "phi1"},
    {"PR2-1", "pr2_1.yaml", "phi2"},           {"PR2-2 k=2", "pr2_2_k2.yaml", "phi3"},
    {"PR2-2 k=3", "pr2_2_k3.yaml", "phi3"},    {"PR2-2 k=4", "pr2_2_k4.yaml", "phi3"},
    {"blocker", "blocker.yaml", "serve"},      {"shelf", "shelf.yaml", "stock"},
    {"cabinet", "cabinet.yaml", "stow"},
    // The case studies on the published descriptions (meshes, SRDF; issue 17)
    // and the vendor robots' scenes.
    {"Baxter (real)", "baxter_real.yaml", "phi4"}, {"PR2-1 (real)", "pr2_1_real.yaml", "phi1"},
    {"PR2-1 (real)", "pr2_1_real.yaml", "phi2"},   {"Panda", "panda_table.yaml", "deliver"},
    {"UR5", "ur5_table.yaml", "ordered"},
};

struct Lengths {
  double joint = 0, tool = 0;
};

Lengths lengths(const ltlmp::motion::World& w, const ltlmp::planner::PlanFile& p) {
  Lengths out;
  for (const auto& m : p.motions)
    for (std::size_t i = 1; i < m.path.size(); ++i) {
      const auto& a = m.path[i - 1];
      const auto& b = m.path[i];
      double sq = 0, mx = 0;
      for (std::size_t j = 0; j < a.size(); ++j) {
        sq += (b[j] - a[j]) * (b[j] - a[j]);
        mx = std::max(mx, std::abs(b[j] - a[j]));
      }
      out.joint += std::sqrt(sq);
      const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(mx / 0.01)));
      std::vector<double> q(a.size());
      Eigen::Vector3d prev = w.robot.tool_pose(a).translation();
      for (std::size_t k = 1; k <= n; ++k) {
        const double s = static_cast<double>(k) / static_cast<double>(n);
        for (std::size_t j = 0; j < a.size(); ++j) q[j] = a[j] + s * (b[j] - a[j]);
        const Eigen::Vector3d x = w.robot.tool_pose(q).translation();
        out.tool += (x - prev).norm();
        prev = x;
      }
    }
  return out;
}

std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> out;
  std::size_t b = 0;
  while (b <= list.size()) {
    const std::size_t e = std::min(list.find(',', b), list.size());
    if (e > b) out.push_back(list.substr(b, e - b));
    b = e + 1;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 50;
  long roadmap_samples = -1;  // -1: OmplOptions' default
  std::string out_file;
  std::vector<std::string> filters;
  std::vector<std::string> planners = {"RRTConnect", "KPIECE1"}, abstractions = {"manipulation", "naive"},
                           reuses = {"fresh"};
  const char* usage =
      "usage: table51_e2e [--seeds N] [--filter SUBSTRING]... [--out FILE] [--planners LIST] "
      "[--abstractions LIST] [--reuse fresh,roadmap] [--roadmap-samples N]\n";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) {
      seeds = std::atoi(argv[++i]);
    } else if (a == "--filter" && i + 1 < argc) {
      filters.emplace_back(argv[++i]);
    } else if (a == "--out" && i + 1 < argc) {
      out_file = argv[++i];
    } else if (a == "--planners" && i + 1 < argc) {
      planners = split(argv[++i]);
    } else if (a == "--abstractions" && i + 1 < argc) {
      abstractions = split(argv[++i]);
    } else if (a == "--reuse" && i + 1 < argc) {
      reuses = split(argv[++i]);
    } else if (a == "--roadmap-samples" && i + 1 < argc) {
      roadmap_samples = std::atol(argv[++i]);
    } else {
      std::cerr << usage;
      return 2;
    }
  }
  for (const auto& r : reuses) {
    try {
      (void)ltlmp::motion::parse_motion_reuse(r);
    } catch (const std::invalid_argument& e) {
      std::cerr << "table51_e2e: --reuse: " << e.what() << "\n";
      return 2;
    }
  }
  if (seeds < 1) {
    std::cerr << "table51_e2e: --seeds must be at least 1\n";
    return 2;
  }
  std::ofstream file;
  if (!out_file.empty()) {
    file.open(out_file);
    if (!file) {
      std::cerr << "table51_e2e: cannot write " << out_file << "\n";
      return 2;
    }
  }
  std::ostream& out = out_file.empty() ? std::cout : file;
  const std::string dir = std::string(LTLMP_SOURCE_DIR) + "/data/scenarios/";

  struct Config {
    std::string planner, reuse, name;
  };
  for (const auto& row : kRows) {
    for (const auto& abstraction : abstractions) {
      std::vector<Config> configs;
      for (const auto& reuse : reuses) {
        for (const auto& planner : planners) {
          const std::string name = fmt::format("{} {} {} {} {}", row.scene, row.task, abstraction, planner, reuse);
          const bool match = filters.empty() || std::any_of(filters.begin(), filters.end(), [&](const std::string& f) {
                               return name.find(f) != std::string::npos;
                             });
          if (match) configs.push_back({planner, reuse, name});
        }
      }
      if (configs.empty()) continue;
      auto loaded = ltlmp::scene::load_scenario_file(dir + row.file);
      if (!loaded) {
        std::cerr << loaded.error << "\n";
        return 2;
      }
      const auto& s = *loaded.scenario;
      const auto world = ltlmp::motion::load_world(dir + row.file);
      const ltlmp::planner::WorldGeometry geometry(world);
      for (int seed = 1; seed <= seeds; ++seed) {
        for (const auto& c : configs) {
          ltlmp::motion::OmplOptions oo;
          oo.planner = c.planner;
          oo.reuse = ltlmp::motion::parse_motion_reuse(c.reuse);
          if (roadmap_samples >= 0) oo.roadmap_samples = static_cast<std::size_t>(roadmap_samples);
          oo.seed = static_cast<std::uint32_t>(seed);
          oo.resolution = 0.0005;  // `ltlmp plan`'s default
          ltlmp::motion::OmplBackend backend(world, oo);
          ltlmp::planner::SynergisticOptions so;
          so.abstraction = abstraction;
          const auto t0 = std::chrono::steady_clock::now();
          const auto r = ltlmp::planner::plan(s, *s.task(row.task), geometry, backend, so);
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const auto report = ltlmp::planner::validate(s, r.plan, world.get());
          const Lengths len = r.solved() ? lengths(*world, r.plan) : Lengths{};
          nlohmann::json j{{"scene", row.scene},
                           {"task", row.task},
                           {"abstraction", abstraction},
                           {"planner", c.planner},
                           {"reuse", c.reuse},
                           {"seed", seed},
                           {"status", r.plan.status},
                           {"valid", r.solved() && report.valid()},
                           {"t_task", r.plan.stats.task_time_s},
                           {"t_motion", r.plan.stats.motion_time_s},
                           {"wall", wall},
                           {"iterations", r.plan.stats.iterations},
                           {"queries", r.queries},
                           {"cost", r.plan.cost ? nlohmann::json(*r.plan.cost) : nlohmann::json(nullptr)},
                           {"steps", r.plan.steps.size()},
                           {"joint_length", len.joint},
                           {"tool_distance", len.tool}};
          if (r.solved() && !report.valid()) j["problems"] = report.lines();
          out << j.dump() << "\n" << std::flush;
        }
      }
      for (const auto& c : configs) std::cerr << "table51_e2e: " << c.name << " done\n";
    }
  }
  return 0;
}
