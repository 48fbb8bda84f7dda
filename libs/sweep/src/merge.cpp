#include <ltlmp/sweep/merge.hpp>

#include <fmt/core.h>
#include <optional>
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

}  // namespace

std::string MergeResult::describe() const {
  std::string out;
  if (!missing.empty()) out += fmt::format("{} runs missing: {}. ", missing.size(), first_few(missing));
  if (!duplicated.empty())
    out += fmt::format("{} runs recorded more than once: {}. ", duplicated.size(), first_few(duplicated));
  if (!foreign.empty()) out += fmt::format("{} records not of this sweep: {}. ", foreign.size(), first_few(foreign, 3));
  if (out.empty()) out = fmt::format("complete: {} runs. ", records.size());
  if (torn_lines > 0) out += fmt::format("({} torn last lines skipped.)", torn_lines);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

MergeResult merge_records(const Sweep& sweep, const std::vector<std::filesystem::path>& files) {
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
      if (++count[it->second] == 2) out.duplicated.push_back(it->first);
      if (!found[it->second]) found[it->second] = std::move(rec);
    }
  }
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (found[i])
      out.records.push_back(std::move(*found[i]));
    else
      out.missing.push_back(sweep.runs[i].id);
  }
  return out;
}

std::string to_json_lines(const std::vector<nlohmann::json>& records) {
  std::string out;
  for (const auto& r : records) out += r.dump() + "\n";
  return out;
}

}  // namespace ltlmp::sweep
