#include <ltlmp/sweep/merge.hpp>

#include <algorithm>
#include <fmt/core.h>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include <ltlmp/sweep/record_log.hpp>

namespace ltlmp::sweep {
namespace {

std::string first_few(const std::vector<std::string>& ids, std::size_t n = 5) {
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < n; ++i) out += (i ? ", '" : "'") + ids[i] + "'";
  if (ids.size() > n) out += fmt::format(" and {} more", ids.size() - n);
  return out;
}

// A record's provenance as "key: value" leaves ("revision", "inputs.FILE"):
// a record without one (written before records had it) has "(none)".
std::map<std::string, std::string> leaves(const nlohmann::json& rec) {
  std::map<std::string, std::string> out;
  const auto it = rec.find("provenance");
  if (it == rec.end() || !it->is_object()) return out;
  for (const auto& [k, v] : it->items()) {
    if (v.is_object()) {
      for (const auto& [k2, v2] : v.items()) out[k + "." + k2] = v2.is_string() ? v2.get<std::string>() : v2.dump();
    } else {
      out[k] = v.is_string() ? v.get<std::string>() : v.dump();
    }
  }
  return out;
}

// One line per provenance key whose value differs between `records` (of
// those keys for which `wanted` holds), each prefixed with `prefix`.
template <class Wanted>
void differences(const std::vector<const nlohmann::json*>& records, Wanted wanted, const std::string& prefix,
                 std::vector<std::string>& out) {
  std::vector<std::map<std::string, std::string>> all;
  std::set<std::string> keys;
  for (const auto* r : records) {
    all.push_back(leaves(*r));
    for (const auto& [k, v] : all.back())
      if (wanted(k)) keys.insert(k);
  }
  for (const auto& k : keys) {
    // value -> (count, first id), in order of first appearance
    std::vector<std::pair<std::string, std::pair<std::size_t, std::string>>> values;
    for (std::size_t i = 0; i < records.size(); ++i) {
      const auto it = all[i].find(k);
      const std::string v = it == all[i].end() ? "(none)" : it->second;
      auto at = std::find_if(values.begin(), values.end(), [&](const auto& e) { return e.first == v; });
      if (at == values.end())
        values.push_back({v, {1, records[i]->value("id", std::string("?"))}});
      else
        ++at->second.first;
    }
    if (values.size() < 2) continue;
    std::string line = prefix + k + ": ";
    for (std::size_t i = 0; i < values.size(); ++i)
      line += fmt::format("{}{} ({} runs, e.g. '{}')", i ? ", " : "", values[i].first, values[i].second.first,
                          values[i].second.second);
    out.push_back(std::move(line));
  }
}

// The ltlmp that ran them must agree over all records; the input files'
// hashes within each scene (scenes have files of their own).
std::vector<std::string> provenance_differences(const std::vector<nlohmann::json>& records) {
  std::vector<std::string> out;
  std::vector<const nlohmann::json*> all;
  std::map<std::string, std::vector<const nlohmann::json*>> by_scene;
  std::vector<std::string> scenes;  // in order of first appearance
  for (const auto& r : records) {
    all.push_back(&r);
    const std::string scene = r.value("scene", std::string());
    if (by_scene.find(scene) == by_scene.end()) scenes.push_back(scene);
    by_scene[scene].push_back(&r);
  }
  const auto is_input = [](const std::string& k) { return k.rfind("inputs.", 0) == 0; };
  differences(all, [&](const std::string& k) { return !is_input(k); }, "", out);
  for (const auto& scene : scenes) differences(by_scene[scene], is_input, "scene " + scene + ": ", out);
  return out;
}

}  // namespace

std::string MergeResult::describe() const {
  std::string out;
  if (!missing.empty()) out += fmt::format("{} runs missing: {}. ", missing.size(), first_few(missing));
  if (!duplicated.empty())
    out += fmt::format("{} runs recorded more than once: {}. ", duplicated.size(), first_few(duplicated));
  if (!foreign.empty()) out += fmt::format("{} records not of this sweep: {}. ", foreign.size(), first_few(foreign, 3));
  if (!mixed.empty()) {
    out += "records of different provenance (another ltlmp or edited inputs; --allow-mixed merges them): ";
    for (std::size_t i = 0; i < mixed.size(); ++i) out += (i ? "; " : "") + mixed[i];
    out += ". ";
  }
  if (out.empty()) out = fmt::format("complete: {} runs. ", records.size());
  if (dropped > 0) out += fmt::format("({} records of runs recorded before dropped: --dedupe.) ", dropped);
  if (torn_lines > 0) out += fmt::format("({} torn last lines skipped.)", torn_lines);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

MergeResult merge_records(const Sweep& sweep, const std::vector<std::filesystem::path>& files,
                          const MergeOptions& options) {
  MergeResult out;
  std::unordered_map<std::string, std::size_t> index;
  for (const auto& r : sweep.runs) index.emplace(r.id, r.index);
  std::vector<std::optional<nlohmann::json>> found(sweep.runs.size());
  std::vector<std::size_t> count(sweep.runs.size(), 0);
  for (const auto& file : files) {
    if (!std::filesystem::exists(file)) throw RecordError(fmt::format("{}: no such record file", file.string()));
    RecordFile f = read_records(file);
    if (f.torn_bytes > 0) ++out.torn_lines;
    std::size_t line = 0;
    for (auto& rec : f.records) {
      ++line;
      std::string id, name;
      try {
        id = rec.at("id").get<std::string>();
        name = rec.at("sweep").get<std::string>();
      } catch (const nlohmann::json::exception&) {
        out.foreign.push_back(fmt::format("{}:{}: no \"sweep\" and \"id\"", file.string(), line));
        continue;
      }
      if (name != sweep.name) {
        out.foreign.push_back(fmt::format("{}:{}: of sweep '{}'", file.string(), line, name));
        continue;
      }
      const auto it = index.find(id);
      if (it == index.end()) {
        out.foreign.push_back(fmt::format("{}:{}: run '{}' is not in {}", file.string(), line, id,
                                          sweep.file.string()));
        continue;
      }
      if (++count[it->second] == 2 && !options.dedupe) out.duplicated.push_back(it->first);
      if (count[it->second] >= 2 && options.dedupe) ++out.dropped;
      if (!found[it->second]) found[it->second] = std::move(rec);
    }
  }
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (found[i])
      out.records.push_back(std::move(*found[i]));
    else
      out.missing.push_back(sweep.runs[i].id);
  }
  if (!options.allow_mixed) out.mixed = provenance_differences(out.records);
  return out;
}

std::string to_json_lines(const std::vector<nlohmann::json>& records) {
  std::string out;
  for (const auto& r : records) out += r.dump() + "\n";
  return out;
}

}  // namespace ltlmp::sweep
