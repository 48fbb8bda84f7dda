// Thesis Table 5.1 end to end with motions (docs/results.md): every case study
// and clutter scene x {manipulation, naive} x {RRTConnect, KPIECE1} x seeds,
// each run `ltlmp plan`'s defaults in-process, each plan checked by
// planner::validate (what `ltlmp validate` runs), one JSON line per run:
//
//   table51_e2e [--seeds N] [--filter SUBSTRING] [--out FILE]   (default: 50, all, stdout)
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

}  // namespace

int main(int argc, char** argv) {
  int seeds = 50;
  std::string filter, out_file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc) {
      seeds = std::atoi(argv[++i]);
    } else if (a == "--filter" && i + 1 < argc) {
      filter = argv[++i];
    } else if (a == "--out" && i + 1 < argc) {
      out_file = argv[++i];
    } else {
      std::cerr << "usage: table51_e2e [--seeds N] [--filter SUBSTRING] [--out FILE]\n";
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

  for (const auto& row : kRows) {
    for (const char* abstraction : {"manipulation", "naive"}) {
      for (const char* planner : {"RRTConnect", "KPIECE1"}) {
        const std::string name = fmt::format("{} {} {} {}", row.scene, row.task, abstraction, planner);
        if (!filter.empty() && name.find(filter) == std::string::npos) continue;
        auto loaded = ltlmp::scene::load_scenario_file(dir + row.file);
        if (!loaded) {
          std::cerr << loaded.error << "\n";
          return 2;
        }
        const auto& s = *loaded.scenario;
        const auto world = ltlmp::motion::load_world(dir + row.file);
        const ltlmp::planner::WorldGeometry geometry(world);
        for (int seed = 1; seed <= seeds; ++seed) {
          ltlmp::motion::OmplOptions oo;
          oo.planner = planner;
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
                           {"planner", planner},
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
        std::cerr << "table51_e2e: " << name << " done\n";
      }
    }
  }
  return 0;
}
