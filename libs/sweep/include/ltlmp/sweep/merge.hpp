#pragma once
// Merging shard record files: every run of the sweep must be present
// exactly once over all the files (matched by the record's "id"). Torn last
// lines (a shard killed mid-write and never resumed) are skipped and
// counted; a record of a run the sweep does not have, or of another sweep,
// is an error, as is a run found twice or not at all, and records of
// different provenance (provenance.hpp: another ltlmp revision, an edited
// scenario or geometry file) unless MergeOptions::allow_mixed.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <ltlmp/sweep/sweep_file.hpp>

namespace ltlmp::sweep {

struct MergeResult {
  std::vector<nlohmann::json> records;   // in sweep order; complete() only if one per run
  std::vector<std::string> missing;      // run ids with no record
  std::vector<std::string> duplicated;   // run ids with more than one
  std::vector<std::string> foreign;      // "FILE:LINE: why" for records not of this sweep
  // Records of more than one provenance: one line per key whose value
  // differs ("inputs.panda_table.yaml: sha256:ab12… (14 runs, e.g. 'ID'),
  // sha256:cd34… (6 runs, e.g. 'ID')"); empty when all agree or allowed.
  std::vector<std::string> mixed;
  std::size_t torn_lines = 0;
  std::size_t dropped = 0;               // MergeOptions::dedupe: records of runs recorded before, left out
  [[nodiscard]] bool complete() const {
    return missing.empty() && duplicated.empty() && foreign.empty() && mixed.empty();
  }
  // One paragraph for the user: what is wrong, with the first few ids.
  [[nodiscard]] std::string describe() const;
};

// Throws RecordError for a file that cannot be read or a line that is not
// JSON.
struct MergeOptions {
  bool allow_mixed = false;  // records of several provenances are one experiment (`sweep merge --allow-mixed`)
  // A run recorded more than once keeps its first record (in the order of
  // the files and their lines) instead of failing the merge (`sweep merge
  // --dedupe`: shard files written twice by an old interrupted resume).
  bool dedupe = false;
};
MergeResult merge_records(const Sweep& sweep, const std::vector<std::filesystem::path>& files,
                          const MergeOptions& options = {});

// The records as JSON lines (one per line, newline-terminated).
std::string to_json_lines(const std::vector<nlohmann::json>& records);

}  // namespace ltlmp::sweep
