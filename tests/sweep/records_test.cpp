// Record files (one fsync'd JSON line per run), torn last lines, and the
// merge check: every run once.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <ltlmp/sweep/merge.hpp>
#include <ltlmp/sweep/record_log.hpp>
#include <ltlmp/sweep/sweep_file.hpp>

#include "scratch.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path records_scratch(const std::string& name) { return ltlmp::test::scratch_dir("test-sweep", name); }

using ltlmp::test::slurp;

const fs::path kRecordsTiny = fs::path(LTLMP_SOURCE_DIR) / "tests/sweep/data/tiny.yaml";

json record(const ltlmp::sweep::Run& r) { return {{"sweep", "tiny"}, {"id", r.id}, {"status", "solved"}}; }

}  // namespace

TEST_CASE("records are appended one line each and read back", "[sweep][records]") {
  const fs::path f = records_scratch("append") / "shard.jsonl";
  {
    ltlmp::sweep::RecordLog log(f);
    CHECK(log.existing().empty());
    log.append({{"id", "a"}, {"n", 1}});
    log.append({{"id", "b"}, {"n", 2}});
  }
  CHECK(slurp(f) == "{\"id\":\"a\",\"n\":1}\n{\"id\":\"b\",\"n\":2}\n");
  ltlmp::sweep::RecordLog again(f);
  REQUIRE(again.existing().size() == 2);
  CHECK(again.existing()[1]["n"] == 2);
  CHECK(again.torn_bytes() == 0);
}

TEST_CASE("a torn last line (a kill mid-write) is cut on resume, and nothing else", "[sweep][records]") {
  const fs::path f = records_scratch("torn") / "shard.jsonl";
  std::ofstream(f) << "{\"id\":\"a\"}\n{\"id\":\"b\",\"stat";
  const auto read = ltlmp::sweep::read_records(f);
  CHECK(read.records.size() == 1);
  CHECK(read.torn_bytes == 15);
  {
    ltlmp::sweep::RecordLog log(f);
    CHECK(log.torn_bytes() == 15);
    REQUIRE(log.existing().size() == 1);
    log.append({{"id", "b"}});
  }
  CHECK(slurp(f) == "{\"id\":\"a\"}\n{\"id\":\"b\"}\n");
}

TEST_CASE("a complete line that is not a JSON object is refused, naming file and line", "[sweep][records]") {
  const fs::path f = records_scratch("corrupt") / "shard.jsonl";
  std::ofstream(f) << "{\"id\":\"a\"}\nnot json\n{\"id\":\"c\"}\n";
  try {
    ltlmp::sweep::RecordLog log(f);
    FAIL("accepted a corrupt record file");
  } catch (const ltlmp::sweep::RecordError& e) {
    CHECK_THAT(e.what(), Catch::Contains("shard.jsonl:2: not a JSON object"));
  }
  CHECK(slurp(f) == "{\"id\":\"a\"}\nnot json\n{\"id\":\"c\"}\n");  // left as it was
}

TEST_CASE("merge finds every run once, or says which are missing and which twice", "[sweep][records]") {
  const auto sw = ltlmp::sweep::load_sweep_file(kRecordsTiny);
  const fs::path d = records_scratch("merge");
  {
    ltlmp::sweep::RecordLog a(d / "a.jsonl"), b(d / "b.jsonl");
    for (const auto& r : sw.runs) (r.index % 2 ? a : b).append(record(r));
  }
  auto m = ltlmp::sweep::merge_records(sw, {d / "a.jsonl", d / "b.jsonl"});
  REQUIRE(m.complete());
  REQUIRE(m.records.size() == sw.runs.size());
  for (std::size_t i = 0; i < sw.runs.size(); ++i) CHECK(m.records[i]["id"] == sw.runs[i].id);  // sweep order
  CHECK(m.describe() == "complete: 30 runs.");

  // A torn tail is skipped; the run it was writing counts as missing.
  std::ofstream(d / "c.jsonl") << record(sw.runs[0]).dump() << "\n" << record(sw.runs[1]).dump().substr(0, 20);
  m = ltlmp::sweep::merge_records(sw, {d / "c.jsonl"});
  CHECK_FALSE(m.complete());
  CHECK(m.missing.size() == 29);
  CHECK(m.torn_lines == 1);
  CHECK_THAT(m.describe(), Catch::Contains("29 runs missing: '" + sw.runs[1].id + "'") &&
                               Catch::Contains("and 24 more") && Catch::Contains("1 torn last lines skipped"));

  m = ltlmp::sweep::merge_records(sw, {d / "a.jsonl", d / "b.jsonl", d / "c.jsonl"});
  CHECK(m.missing.empty());
  CHECK(m.duplicated.size() == 1);
  CHECK(m.duplicated[0] == sw.runs[0].id);
  CHECK_THAT(m.describe(), Catch::Contains("1 runs recorded more than once"));
  // --dedupe: the run's first record kept (c.jsonl's, the third file's, is
  // dropped), complete.
  ltlmp::sweep::MergeOptions dd;
  dd.dedupe = true;
  m = ltlmp::sweep::merge_records(sw, {d / "a.jsonl", d / "b.jsonl", d / "c.jsonl"}, dd);
  CHECK(m.complete());
  CHECK(m.dropped == 1);
  CHECK(m.records.size() == sw.runs.size());
  CHECK_THAT(m.describe(), Catch::Contains("1 records of runs recorded before dropped"));

  std::ofstream(d / "d.jsonl") << json{{"sweep", "other"}, {"id", sw.runs[0].id}}.dump() << "\n"
                               << json{{"sweep", "tiny"}, {"id", "nope"}}.dump() << "\n";
  m = ltlmp::sweep::merge_records(sw, {d / "a.jsonl", d / "b.jsonl", d / "d.jsonl"});
  CHECK(m.foreign.size() == 2);
  CHECK_THAT(m.foreign[0], Catch::Contains("d.jsonl:1: of sweep 'other'"));
  CHECK_THAT(m.foreign[1], Catch::Contains("d.jsonl:2: run 'nope' is not in"));

  CHECK_THROWS_AS(ltlmp::sweep::merge_records(sw, {d / "absent.jsonl"}), ltlmp::sweep::RecordError);
}

TEST_CASE("a record file has one writer: a second is refused naming the first one's pid, the lock goes with it",
          "[sweep][records]") {
  const fs::path f = records_scratch("lock") / "shard.jsonl";
  {
    ltlmp::sweep::RecordLog first(f);
    first.append({{"id", "a"}});
    try {
      ltlmp::sweep::RecordLog second(f);  // another open file: flock conflicts within one process too
      FAIL("two writers of one record file");
    } catch (const ltlmp::sweep::RecordError& e) {
      CHECK_THAT(e.what(), Catch::Contains("shard.jsonl' is being written by another ltlmp (pid " +
                                           std::to_string(::getpid()) + ")"));
    }
    CHECK(slurp(f) == "{\"id\":\"a\"}\n");  // untouched by the refused writer
  }
  ltlmp::sweep::RecordLog again(f);  // the first closed: free
  CHECK(again.existing().size() == 1);
}
