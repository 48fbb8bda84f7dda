// Provenance (sweep/provenance.hpp): SHA-256 against FIPS 180-2's examples,
// a run's record naming the ltlmp that ran it and a hash of each file its
// world was read from, and merge refusing records of different provenance
// (issue 35 item 12: shards run on an edited scene merged silently).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <ltlmp/motion/world.hpp>
#include <ltlmp/sweep/merge.hpp>
#include <ltlmp/sweep/provenance.hpp>
#include <ltlmp/sweep/record_log.hpp>
#include <ltlmp/sweep/sweep_file.hpp>

#include "scratch.hpp"

namespace {
namespace fs = std::filesystem;
using nlohmann::json;
const fs::path kProvenanceTiny = fs::path(LTLMP_SOURCE_DIR) / "tests/sweep/data/tiny.yaml";
}  // namespace

TEST_CASE("sha256 agrees with FIPS 180-2's examples, across block boundaries", "[sweep][provenance]") {
  using ltlmp::sweep::sha256;
  CHECK(sha256("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 56 bytes: the padding needs a second block.
  CHECK(sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  const fs::path f = ltlmp::test::scratch_dir("test-sweep", "sha") / "abc.txt";
  std::ofstream(f, std::ios::binary) << "abc";
  CHECK(ltlmp::sweep::sha256_file(f) == sha256("abc"));
  CHECK_THROWS_WITH(ltlmp::sweep::sha256_file(f.parent_path() / "absent"), Catch::Contains("absent: cannot read it"));
}

TEST_CASE("a run's provenance: the ltlmp that ran it and a hash of every file of its world", "[sweep][provenance]") {
  const auto sw = ltlmp::sweep::load_sweep_file(kProvenanceTiny);
  const auto blocker = std::find_if(sw.runs.begin(), sw.runs.end(), [](const auto& r) { return r.scene == "blocker"; });
  REQUIRE(blocker != sw.runs.end());
  ltlmp::motion::LoadOptions lo;
  lo.compute_images = false;
  const auto world = ltlmp::motion::load_world(blocker->scenario, lo);
  const json p = ltlmp::sweep::provenance(*blocker, world.get());
  CHECK(p["ltlmp"] == "0.1.0");
  const std::string rev = p["revision"];
  CHECK_FALSE(rev.empty());
  CHECK(rev == std::string(ltlmp::sweep::ltlmp_revision()));
  // The scenario, its geometry include and the robot's URDF, named from the
  // scenario's folder.
  const json& in = p["inputs"];
  REQUIRE(in.contains("blocker.yaml"));
  CHECK(in.contains("geometry/blocker.geometry.yaml"));
  bool urdf = false;
  for (const auto& [k, v] : in.items()) {
    CHECK(v.get<std::string>().rfind("sha256:", 0) == 0);
    CHECK(v.get<std::string>().size() == 7 + 64);
    urdf = urdf || k.ends_with(".urdf");
  }
  CHECK(urdf);
  CHECK(in["blocker.yaml"] == "sha256:" + ltlmp::sweep::sha256_file(blocker->scenario));
  // Task-level runs: the scenario file alone.
  const json t = ltlmp::sweep::provenance(sw.runs.front(), nullptr);
  CHECK(t["inputs"].size() == 1);
}

TEST_CASE("merge refuses records of different provenance, naming what differs, unless allowed",
          "[sweep][provenance]") {
  const auto sw = ltlmp::sweep::load_sweep_file(kProvenanceTiny);
  const fs::path d = ltlmp::test::scratch_dir("test-sweep", "mixed");
  // Each scene's records name its own files: those differ between scenes
  // and are compared within a scene; the ltlmp that ran them over all.
  const auto prov = [](const ltlmp::sweep::Run& r, const std::string& hash) {
    return json{{"ltlmp", "0.1.0"}, {"revision", "abc"}, {"inputs", {{r.scene + ".yaml", hash}}}};
  };
  const auto rec = [](const ltlmp::sweep::Run& r, const json& p) {
    return json{{"sweep", "tiny"}, {"id", r.id}, {"scene", r.scene}, {"provenance", p}};
  };
  std::size_t baxter = 0;
  {
    ltlmp::sweep::RecordLog a(d / "a.jsonl"), b(d / "b.jsonl");
    for (const auto& r : sw.runs) {
      // Shard b ran on an edited Baxter scene, its first 3 runs of it.
      const bool edited = !(r.index % 2) && r.scene == "Baxter" && baxter++ < 3;
      (r.index % 2 ? a : b).append(rec(r, prov(r, edited ? "sha256:22" : "sha256:11")));
    }
  }
  auto m = ltlmp::sweep::merge_records(sw, {d / "a.jsonl", d / "b.jsonl"});
  CHECK_FALSE(m.complete());
  REQUIRE(m.mixed.size() == 1);
  CHECK_THAT(m.mixed[0], Catch::StartsWith("scene Baxter: inputs.Baxter.yaml: sha256:22 (3 runs, e.g. '" +
                                           sw.runs[0].id + "'), sha256:11 ("));
  CHECK_THAT(m.describe(), Catch::Contains("records of different provenance") && Catch::Contains("--allow-mixed"));
  ltlmp::sweep::MergeOptions allow;
  allow.allow_mixed = true;
  CHECK(ltlmp::sweep::merge_records(sw, {d / "a.jsonl", d / "b.jsonl"}, allow).complete());
  // Another revision in one record; records without provenance (written
  // before records had it) differ from those with.
  {
    ltlmp::sweep::RecordLog c(d / "c.jsonl");
    for (const auto& r : sw.runs) {
      json p = prov(r, "sha256:11");
      if (r.index == 1) p["revision"] = "def";
      c.append(r.index == 0 ? json{{"sweep", "tiny"}, {"id", r.id}, {"scene", r.scene}} : rec(r, p));
    }
  }
  m = ltlmp::sweep::merge_records(sw, {d / "c.jsonl"});
  REQUIRE(m.mixed.size() == 3);
  CHECK_THAT(m.mixed[0], Catch::StartsWith("ltlmp: (none) (1 runs"));
  // (Values in order of first appearance: sweep order.)
  CHECK(m.mixed[1] == "revision: (none) (1 runs, e.g. '" + sw.runs[0].id + "'), def (1 runs, e.g. '" + sw.runs[1].id +
                          "'), abc (28 runs, e.g. '" + sw.runs[2].id + "')");
  CHECK_THAT(m.mixed[2], Catch::StartsWith("scene " + sw.runs[0].scene + ": inputs." + sw.runs[0].scene +
                                           ".yaml: (none) (1 runs"));
}
