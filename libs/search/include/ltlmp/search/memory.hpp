#pragma once
// Memory budgets as users write them (`--max-memory 2G`, Python's
// max_memory="512M") and the default budget of a search.
#include <cctype>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unistd.h>

namespace ltlmp::search {

// "SIZE" with a unit K, M, G or T (binary; "KiB", "MB" and the like are read
// the same), or a plain number of MiB; std::nullopt when it is none of these
// or not positive.
inline std::optional<std::uint64_t> parse_memory_size(std::string_view text) {
  const std::string t(text);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(t, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit = t.substr(used);
  for (auto& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (unit.size() >= 2 && unit.back() == 'B') unit.pop_back();
  if (unit.size() == 2 && unit.back() == 'I') unit.pop_back();
  double scale = 0;
  if (unit.empty()) scale = 1024.0 * 1024;
  else if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = 1024.0 * 1024;
  else if (unit == "G") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T") scale = 1024.0 * 1024 * 1024 * 1024;
  if (used == 0 || scale == 0 || !(v > 0) || v * scale > 1.8e19) return std::nullopt;
  return static_cast<std::uint64_t>(v * scale);
}

// Half of this machine's physical memory (4 GiB when it cannot be read), so
// that the machine stays usable while a search fills its budget.
inline std::uint64_t default_memory_budget() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return std::uint64_t{4} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
}

}  // namespace ltlmp::search
