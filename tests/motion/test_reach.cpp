// Reachability that says why (docs/reach.md): a scene built to fail each way
// (tests/motion/data/reach_causes.yaml) names each cause with what caused it;
// a location no object can be grasped at is an error that names the
// dominant cause and the candidate that came nearest.
#include <catch2/catch.hpp>

#include <map>
#include <string>

#include "ltlmp/motion/errors.hpp"
#include "ltlmp/motion/reach.hpp"
#include "ltlmp/motion/world.hpp"
#include "support.hpp"

using namespace ltlmp::motion;
using ltlmp::motion::test::source;

namespace {
std::shared_ptr<const World> causes_world() {
  LoadOptions lo;
  lo.compute_images = false;  // FAR has no pre-image for any object: loading its images is an error
  return load_world(source("tests/motion/data/reach_causes.yaml"), lo);
}
const ReachRecord& record(const World& w, const std::vector<ReachRecord>& rs, const std::string& loc,
                          const std::string& obj, GraspKind kind) {
  for (const auto& r : rs)
    if (w.locations[r.location].name == loc && w.objects[r.object].name == obj &&
        w.objects[r.object].grasps[r.grasp].kind == kind)
      return r;
  FAIL("no record for " << loc << " " << obj);
  throw 0;
}
}  // namespace

TEST_CASE("reach: a scene built to fail each way names every cause", "[motion][reach]") {
  const auto w = causes_world();
  const auto rs = reach(*w);
  // Every location x object x grasp has one record.
  std::size_t grasps = 0;
  for (const auto& o : w->objects) grasps += o.grasps.size();
  CHECK(rs.size() == w->locations.size() * grasps);
  for (const auto& r : rs) INFO(describe(*w, r));

  const auto& ok = record(*w, rs, "OK", "can", GraspKind::side);
  CHECK(ok.cause == ReachCause::none);
  CHECK(ok.images > 0);
  CHECK(record(*w, rs, "OK", "can", GraspKind::top).cause == ReachCause::none);

  const auto& far = record(*w, rs, "FAR", "can", GraspKind::side);
  CHECK(far.cause == ReachCause::ik);
  CHECK(far.position_error > 0.1);  // the closest pose: tens of centimetres short
  CHECK(describe(*w, far).find("no IK solution; the closest pose is") != std::string::npos);

  const auto& behind_top = record(*w, rs, "BEHIND", "can", GraspKind::top);
  CHECK(behind_top.cause == ReachCause::joint_limits);
  REQUIRE_FALSE(behind_top.limits.empty());
  for (const auto& l : behind_top.limits) CHECK((l.value < l.lower || l.value > l.upper));
  const auto& behind_side = record(*w, rs, "BEHIND", "can", GraspKind::side);
  CHECK(behind_side.cause == ReachCause::self_collision);
  CHECK(behind_side.first.rfind("robot:", 0) == 0);
  CHECK(behind_side.second.rfind("robot:", 0) == 0);

  const auto& cage = record(*w, rs, "CAGE", "can", GraspKind::top);
  CHECK(cage.cause == ReachCause::collision);
  CHECK(cage.second == "obstacle:board");

  const auto& post = record(*w, rs, "POST", "can", GraspKind::side);
  CHECK(post.cause == ReachCause::approach_line);
  CHECK(post.how == "blocked");
  CHECK(post.second == "obstacle:post");
  CHECK(post.fraction > 0.0);
  CHECK(post.fraction < 1.0);

  const auto& low = record(*w, rs, "LOW", "can", GraspKind::side);
  CHECK(low.cause == ReachCause::lift_line);
  CHECK(low.first == "held:can");
  CHECK(low.second == "obstacle:lid");

  for (const auto& r : rs)
    if (w->objects[r.object].name == "wide") {
      CHECK(r.cause == ReachCause::too_wide);
      CHECK(r.width > r.opening);
      CHECK(r.opening == Approx(0.06));
    }
}

TEST_CASE("reach: --location and --object narrow the records", "[motion][reach]") {
  const auto w = causes_world();
  ReachOptions o;
  o.location = w->location_index("POST");
  o.object = w->object_index("can");
  const auto rs = reach(*w, o);
  CHECK(rs.size() == w->objects[*o.object].grasps.size());
  for (const auto& r : rs) {
    CHECK(r.location == *o.location);
    CHECK(r.object == *o.object);
  }
}

TEST_CASE("reach: the summary names the most frequent cause and the nearest candidate", "[motion][reach]") {
  const auto w = causes_world();
  ReachOptions o;
  o.location = w->location_index("FAR");
  const auto rs = reach(*w, o);
  const auto s = dominant_cause(rs);
  REQUIRE(s);
  CHECK(s->failed == rs.size());
  CHECK(s->nearest != nullptr);
  // The can is out of reach; the wide box is too wide as well (earlier in the checks).
  CHECK(s->nearest->cause == ReachCause::ik);  // further along the checks than too_wide
  // Every cause is counted; equal counts go to the one further along.
  std::size_t sum = 0;
  for (const auto& [c, n] : s->causes) sum += n;
  CHECK(sum == s->failed);
  REQUIRE(!s->causes.empty());
  CHECK(s->causes.front().first == s->cause);
  for (std::size_t i = 1; i < s->causes.size(); ++i) {
    CHECK(s->causes[i - 1].second >= s->causes[i].second);
    if (s->causes[i - 1].second == s->causes[i].second)
      CHECK(static_cast<int>(s->causes[i - 1].first) > static_cast<int>(s->causes[i].first));
  }
  bool wide = false;
  for (const auto& [c, n] : s->causes) wide = wide || c == ReachCause::too_wide;
  CHECK(wide);
}

TEST_CASE("reach: loading a location no object can be grasped at says why", "[motion][reach]") {
  try {
    (void)load_world(source("tests/motion/data/reach_causes.yaml"));
    FAIL("loaded");
  } catch (const GeometryError& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("location 'FAR' is not reachable") != std::string::npos);
    CHECK(m.find("grasps fail by") != std::string::npos);
    CHECK(m.find("the nearest: FAR can") != std::string::npos);
    CHECK(m.find("no IK solution") != std::string::npos);
    CHECK(m.find("ltlmp reach") != std::string::npos);
  }
}
