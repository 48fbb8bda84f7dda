#include <ltlmp/sweep/ompl_log.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

#include <sqlite3.h>

namespace ltlmp::sweep {
namespace {

// Run properties, in the sorted order ompl::tools::Benchmark prints them.
struct Property {
  const char* name;  // "NAME TYPE", as in the log
  const char* key;   // the record's field
};
const std::vector<Property> kProperties = [] {
  std::vector<Property> p = {
      {"correct solution BOOLEAN", "valid"},     {"cost REAL", "cost"},
      {"iterations INTEGER", "iterations"},      {"memory REAL", "peak_rss_mib"},
      {"motion time REAL", "t_motion"},
      {"plan status ENUM", "status"},            {"product nodes INTEGER", "product_nodes"},
      {"queries INTEGER", "queries"},            {"seed INTEGER", "seed"},
      {"solution length REAL", "joint_length"},  {"solved BOOLEAN", "solved"},
      {"steps INTEGER", "steps"},                {"task time REAL", "t_task"},
      {"time REAL", "wall"},                     {"tool distance REAL", "tool_distance"},
  };
  std::sort(p.begin(), p.end(), [](const Property& a, const Property& b) { return std::string(a.name) < b.name; });
  return p;
}();
// The plan's statuses, then what ended an isolated run without one.
const std::vector<std::string> kStatuses = {"solved", "infeasible", "timeout",      "stopped",
                                            "crashed", "out_of_memory", "killed"};

std::string word(std::string s) {
  for (char& c : s)
    if (c == ' ' || c == '\t' || c == '/') c = '_';
  return s;
}

std::string value(const nlohmann::json& rec, const std::string& key) {
  if (key == "solved") return rec.value("status", "") == "solved" ? "1" : "0";
  if (key == "status") {
    const auto it = std::find(kStatuses.begin(), kStatuses.end(), rec.value("status", ""));
    return it == kStatuses.end() ? "" : std::to_string(it - kStatuses.begin());
  }
  const auto it = rec.find(key);
  if (it == rec.end() || it->is_null()) return "";
  if (it->is_boolean()) return it->get<bool>() ? "1" : "0";
  if (it->is_number_float()) {
    const double v = it->get<double>();
    return std::isfinite(v) ? fmt::format("{}", v) : "";
  }
  if (it->is_number()) return it->dump();
  return "";
}

std::string planner_name(const nlohmann::json& rec) {
  const std::string p = rec.value("planner", "?");
  return fmt::format("{}/{}/{}", rec.value("abstraction", "?"), rec.value("search", "?"),
                     rec.value("reuse", "fresh") == "roadmap" ? "roadmap+" + p : p);
}

std::string date_of(const std::string& iso) {  // 2026-12-17T05:39:05Z -> 2026-12-17 05:39:05
  std::string d = iso;
  std::replace(d.begin(), d.end(), 'T', ' ');
  if (!d.empty() && d.back() == 'Z') d.pop_back();
  return d.empty() ? "unknown" : d;
}

std::string machine_line(const nlohmann::json& m) {
  return fmt::format("{}: {}, {} cores, {} MiB, {}", m.value("host", "unknown"), m.value("cpu", "unknown"),
                     m.value("cores", 0), m.value("memory_mib", 0), m.value("kernel", "unknown"));
}

}  // namespace

std::vector<OmplLog> ompl_logs(const Sweep& sweep, const std::vector<nlohmann::json>& records) {
  struct Experiment {
    std::string scene, scenario, task;
    double query_time = 0, time_limit = 0;
    std::vector<std::string> planners;                      // in first-seen order
    std::map<std::string, std::vector<const nlohmann::json*>> runs;  // by planner
    std::map<std::string, nlohmann::json> common;           // by planner
  };
  std::vector<std::string> order;
  std::map<std::string, Experiment> exps;
  for (const auto& rec : records) {
    const std::string key = fmt::format("{}|{}|{}|{}", rec.value("scene", ""), rec.value("task", ""),
                                        rec.value("query_time", 0.0), rec.value("time_limit", 0.0));
    auto [it, fresh] = exps.try_emplace(key);
    Experiment& e = it->second;
    if (fresh) {
      order.push_back(key);
      e.scene = rec.value("scene", "");
      e.scenario = rec.value("scenario", "");
      e.task = rec.value("task", "");
      e.query_time = rec.value("query_time", 0.0);
      e.time_limit = rec.value("time_limit", 0.0);
    }
    const std::string p = planner_name(rec);
    if (!e.runs.contains(p)) {
      e.planners.push_back(p);
      e.common[p] = {{"abstraction", rec.value("abstraction", "")},
                     {"motion_planner", rec.value("planner", "")},
                     {"reuse", rec.value("reuse", "")},
                     {"search", rec.value("search", "")}};
    }
    e.runs[p].push_back(&rec);
  }

  std::vector<OmplLog> out;
  std::set<std::string> names;  // scene names that differ only in spaces and '_' get distinct logs
  for (const auto& key : order) {
    const Experiment& e = exps.at(key);
    OmplLog log;
    log.experiment = word(fmt::format("{}:{}:{}:q={:g}:t={:g}", sweep.name, e.scene, e.task, e.query_time,
                                      e.time_limit));
    log.file_name = word(fmt::format("{}.{}.{}.q{:g}.t{:g}.log", sweep.name, e.scene, e.task, e.query_time,
                                     e.time_limit));
    const std::string base = log.file_name.substr(0, log.file_name.size() - 4), experiment = log.experiment;
    for (int k = 2; !names.insert(log.file_name).second; ++k) {
      log.file_name = fmt::format("{}.{}.log", base, k);
      log.experiment = fmt::format("{}:{}", experiment, k);
    }
    std::set<std::string> hosts;
    std::vector<std::string> machines;
    std::string first_start;
    double total = 0;
    std::size_t max_runs = 0;
    long long first_seed = -1;
    double memory_limit = 0;  // MiB, of isolated runs (`sweep run --isolate --memory-limit`)
    std::string formula;
    for (const auto& p : e.planners) {
      max_runs = std::max(max_runs, e.runs.at(p).size());
      for (const auto* r : e.runs.at(p)) {
        total += r->value("wall", 0.0);
        const std::string st = r->value("started", "");
        if (!st.empty() && (first_start.empty() || st < first_start)) first_start = st;
        if (first_seed < 0) first_seed = r->value("seed", 0LL);
        if (auto m = r->find("machine"); m != r->end() && m->is_object()) {
          if (hosts.insert(m->value("host", "unknown")).second) machines.push_back(machine_line(*m));
        }
        if (formula.empty()) formula = r->value("formula", "");
        if (auto iso = r->find("isolated"); iso != r->end() && iso->is_object())
          memory_limit = std::max(memory_limit, iso->value("memory_mib", 0.0));
      }
    }
    std::string host_list;
    for (const auto& h : hosts) host_list += (host_list.empty() ? "" : ",") + word(h);
    std::ostringstream o;
    o << "ltlmp version " << LTLMP_VERSION << "\n";
    o << "Experiment " << log.experiment << "\n";
    // Numbers only, as OMPL's log grammar has them (exp_property ::= name
    // property_type "=" num): the scene, task and formula are in the name
    // and the setup block.
    o << "2 experiment properties\n";
    o << "query_time REAL = " << fmt::format("{}", e.query_time) << "\n";
    o << "time_limit REAL = " << fmt::format("{}", e.time_limit) << "\n";
    o << "Running on " << (host_list.empty() ? "UNKNOWN" : host_list) << "\n";
    o << "Starting at " << date_of(first_start) << "\n";
    o << "<<<|\n"
      << fmt::format("ltlmp sweep '{}' ({}): scene '{}' ({}), task '{}': {}\n", sweep.name, sweep.file.string(),
                     e.scene, e.scenario, e.task, formula)
      << fmt::format("budget: {:g} s per motion query, {:g} s per run; one run per seed; time = the whole run\n",
                     e.query_time, e.time_limit)
      << "|>>>\n";
    o << "<<<|\n";
    for (const auto& m : machines) o << m << "\n";
    o << "|>>>\n";
    o << (first_seed < 0 ? 0 : first_seed) << " is the random seed\n";
    o << fmt::format("{}", e.time_limit) << " seconds per run\n";
    o << fmt::format("{}", memory_limit) << " MB per run\n";
    o << max_runs << " runs per planner\n";
    o << fmt::format("{}", total) << " seconds spent to collect the data\n";
    o << "1 enum type\n";
    o << "plan_status";
    for (const auto& s : kStatuses) o << '|' << s;
    o << "\n";
    o << e.planners.size() << " planners\n";
    for (const auto& p : e.planners) {
      o << p << "\n";
      const auto& common = e.common.at(p);
      o << common.size() << " common properties\n";
      for (const auto& [k, v] : common.items()) o << k << " = " << v.get<std::string>() << "\n";
      o << kProperties.size() << " properties for each run\n";
      for (const auto& prop : kProperties) o << prop.name << "\n";
      o << e.runs.at(p).size() << " runs\n";
      for (const auto* r : e.runs.at(p)) {
        for (const auto& prop : kProperties) o << value(*r, prop.key) << "; ";
        o << "\n";
      }
      o << ".\n";
    }
    log.text = o.str();
    out.push_back(std::move(log));
  }
  return out;
}

// ---------------------------------------------------------------------------
// The reader: the grammar of ompl_benchmark_statistics.py's readBenchmarkLog
// (non-MoveIt logs), into the same tables.

namespace {

std::vector<std::string> split_ws(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string quote(const std::string& ident) {
  std::string out = "\"";
  for (char c : ident) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

class Lines {
 public:
  explicit Lines(const std::filesystem::path& file) : file_(file) {
    std::ifstream in(file);
    if (!in) throw OmplLogError(fmt::format("{}: cannot read", file.string()));
    for (std::string l; std::getline(in, l);) lines_.push_back(l);
  }
  [[nodiscard]] bool done() const { return pos_ >= lines_.size(); }
  const std::string& peek() const {
    if (done()) fail("unexpected end of file");
    return lines_[pos_];
  }
  std::string next() {
    const std::string& l = peek();
    ++pos_;
    return l;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw OmplLogError(fmt::format("{}:{}: {}", file_.string(), std::min(pos_ + 1, lines_.size()), what));
  }
  // The same about the line just read.
  [[noreturn]] void fail_last(const std::string& what) const {
    throw OmplLogError(fmt::format("{}:{}: {}", file_.string(), std::max<std::size_t>(pos_, 1), what));
  }
  // "N WORDS..." whose last words are `tail`: N.
  std::optional<std::string> first_if(const std::vector<std::string>& tail) {
    if (done()) return std::nullopt;
    const auto w = split_ws(peek());
    if (w.size() < tail.size() + 1) return std::nullopt;
    for (std::size_t i = 0; i < tail.size(); ++i)
      if (w[w.size() - tail.size() + i] != tail[i]) return std::nullopt;
    ++pos_;
    return w.front();
  }
  long long count(const std::vector<std::string>& tail, const std::string& what) {
    auto v = first_if(tail);
    if (!v) fail("expected " + what);
    return number(*v, what);
  }
  // A count on the line just read: a whole number >= 0, else fail_last().
  long long number(const std::string& word, const std::string& what) const {
    long long n = -1;
    try {
      std::size_t used = 0;
      n = std::stoll(word, &used);
      if (used != word.size()) n = -1;
    } catch (const std::exception&) {
    }
    if (n < 0) fail_last(fmt::format("'{}': expected a count of {}", word, what));
    return n;
  }
  std::string multiline() {
    if (peek().rfind("<<<|", 0) != 0) fail("expected '<<<|'");
    ++pos_;
    std::string v;
    while (peek().rfind("|>>>", 0) != 0) v += next() + "\n";
    ++pos_;
    return v;
  }

 private:
  std::filesystem::path file_;
  std::vector<std::string> lines_;
  std::size_t pos_ = 0;
};

class Db {
 public:
  explicit Db(const std::filesystem::path& path) : path_(path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
      const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
      sqlite3_close(db_);
      throw OmplLogError(fmt::format("cannot write '{}': {}", path.string(), why));
    }
  }
  ~Db() { sqlite3_close(db_); }
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  void exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      const std::string why = err ? err : "?";
      sqlite3_free(err);
      throw OmplLogError(fmt::format("{}: {} (in: {})", path_.string(), why, sql.substr(0, 120)));
    }
  }
  // Runs `sql` with text parameters (nullopt: NULL); returns the first
  // column of every row.
  std::vector<std::string> query(const std::string& sql, const std::vector<std::optional<std::string>>& args = {},
                                 int column = 0) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr) != SQLITE_OK)
      throw OmplLogError(fmt::format("{}: {} (in: {})", path_.string(), sqlite3_errmsg(db_), sql.substr(0, 120)));
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i])
        sqlite3_bind_text(st, static_cast<int>(i + 1), args[i]->c_str(), -1, SQLITE_TRANSIENT);
      else
        sqlite3_bind_null(st, static_cast<int>(i + 1));
    }
    std::vector<std::string> rows;
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
      const auto* t = sqlite3_column_text(st, column);
      rows.emplace_back(t ? reinterpret_cast<const char*>(t) : "");
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE)
      throw OmplLogError(fmt::format("{}: {} (in: {})", path_.string(), sqlite3_errmsg(db_), sql.substr(0, 120)));
    return rows;
  }
  long long last_id() { return sqlite3_last_insert_rowid(db_); }
  std::set<std::string> columns(const std::string& table) {
    auto v = query("PRAGMA table_info(" + table + ")", {}, 1);
    return {v.begin(), v.end()};
  }

 private:
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

std::optional<std::string> cell(const std::string& x) {
  if (x.empty() || x == "nan" || x == "inf") return std::nullopt;
  return x;
}

// Splits "a; b; ; " into a, b, "" (the text after the last "; " dropped).
std::vector<std::string> split_runs(const std::string& line, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t b = 0;
  for (std::size_t e; (e = line.find(sep, b)) != std::string::npos; b = e + sep.size()) out.push_back(line.substr(b, e - b));
  return out;
}

void read_log(Db& db, const std::filesystem::path& file) {
  Lines in(file);
  std::string version = "OMPL 0.0.0";
  {
    const auto w = split_ws(in.peek());
    if (w.size() >= 2 && w[1] == "version") {
      version = w.front() + " " + w.back();
      in.next();
    }
  }
  if (split_ws(in.peek()).empty() || split_ws(in.peek()).front() != "Experiment") in.fail("expected 'Experiment NAME'");
  const std::string expname = split_ws(in.next()).back();
  std::vector<std::pair<std::string, std::pair<std::string, std::string>>> props;  // name -> (value, type)
  if (auto n = in.first_if({"experiment", "properties"})) {
    for (long long i = 0, k = in.number(*n, "experiment properties"); i < k; ++i) {
      const std::string l = in.next();
      const auto eq = l.find(" = ");
      if (eq == std::string::npos) in.fail("expected 'NAME TYPE = VALUE'");
      auto nt = split_ws(l.substr(0, eq));
      if (nt.size() < 2) in.fail("expected 'NAME TYPE = VALUE'");
      std::string name;
      for (std::size_t j = 0; j + 1 < nt.size(); ++j) name += nt[j];
      std::replace(name.begin(), name.end(), '-', '_');
      std::string val = l.substr(eq + 3);
      while (!val.empty() && (val.back() == ' ' || val.back() == '\r')) val.pop_back();
      props.push_back({name, {val, nt.back()}});
    }
  }
  const auto cols = db.columns("experiments");
  auto sorted = props;
  std::sort(sorted.begin(), sorted.end());
  for (const auto& [name, vt] : sorted)
    if (!cols.contains(name)) db.exec("ALTER TABLE experiments ADD " + quote(name) + " " + vt.second);
  {
    const auto w = split_ws(in.peek());
    if (w.empty() || w.front() != "Running") in.fail("expected 'Running on HOST'");
  }
  const std::string host = split_ws(in.next()).back();
  if (in.peek().rfind("Starting", 0) != 0) in.fail("expected 'Starting at DATE'");
  std::string date;
  {
    const auto w = split_ws(in.next());
    for (std::size_t i = 2; i < w.size(); ++i) date += (i > 2 ? " " : "") + w[i];
  }
  const std::string setup = in.multiline();
  std::optional<std::string> cpuinfo;
  if (in.peek().rfind("<<<|", 0) == 0) cpuinfo = in.multiline();
  const auto seed_word = in.first_if({"random", "seed"});
  if (!seed_word) in.fail("expected 'N is the random seed'");
  const auto tl = in.first_if({"seconds", "per", "run"});
  if (!tl) in.fail("expected 'T seconds per run'");
  const auto ml = in.first_if({"MB", "per", "run"});
  if (!ml) in.fail("expected 'M MB per run'");
  long long runcount = -1;
  if (auto n = in.first_if({"runs", "per", "planner"})) runcount = in.number(*n, "runs per planner");
  const auto total = in.first_if({"collect", "the", "data"});
  if (!total) in.fail("expected 'T seconds spent to collect the data'");
  long long nenums = 0;
  {
    const auto w = split_ws(in.peek());
    if (w.size() >= 2 && w[w.size() - 2] == "enum") nenums = in.number(split_ws(in.next()).front(), "enum types");
  }
  for (long long i = 0; i < nenums; ++i) {
    const std::string l = in.next();
    auto parts = split_runs(l + "|", "|");
    if (parts.empty()) in.fail("expected 'NAME|VALUE|...'");
    if (db.query("SELECT name FROM enums WHERE name IS ?", {parts[0]}).empty())
      for (std::size_t j = 1; j < parts.size(); ++j)
        db.query("INSERT INTO enums VALUES (?,?,?)", {parts[0], std::to_string(j - 1), parts[j]});
  }
  std::vector<std::string> names = {"name", "totaltime", "timelimit", "memorylimit", "runcount", "version",
                                    "hostname", "cpuinfo", "date", "seed", "setup"};
  std::vector<std::optional<std::string>> vals = {expname, *total, *tl, *ml, std::to_string(runcount), version,
                                                  host, cpuinfo, date, *seed_word, setup};
  std::string colsql, qs;
  for (const auto& [name, vt] : props) {
    names.push_back(name);
    vals.emplace_back(vt.first);
  }
  for (const auto& n : names) {
    colsql += (colsql.empty() ? "" : ",") + quote(n);
    qs += qs.empty() ? "?" : ",?";
  }
  db.query("INSERT INTO experiments (" + colsql + ") VALUES (" + qs + ")", vals);
  const std::string experiment_id = std::to_string(db.last_id());

  const long long nplanners = in.count({"planners"}, "'N planners'");
  for (long long p = 0; p < nplanners; ++p) {
    const std::string planner = in.next();
    const long long ncommon = in.count({"common", "properties"}, "'N common properties'");
    std::string settings;
    for (long long j = 0; j < ncommon; ++j) settings += in.next() + "\n;";
    auto id = db.query("SELECT id FROM plannerConfigs WHERE (name=? AND settings=?)", {planner, settings});
    std::string planner_id;
    if (id.empty()) {
      db.query("INSERT INTO plannerConfigs VALUES (?,?,?)", {std::nullopt, planner, settings});
      planner_id = std::to_string(db.last_id());
    } else {
      planner_id = id.front();
    }
    auto run_cols = db.columns("runs");
    const long long nprops = in.count({"properties", "for", "each", "run"}, "'N properties for each run'");
    std::vector<std::string> pnames = {"experimentid", "plannerid"};
    for (long long j = 0; j < nprops; ++j) {
      const auto f = split_ws(in.next());
      if (f.size() < 2) in.fail("expected 'NAME TYPE'");
      std::string name;
      for (std::size_t k = 0; k + 1 < f.size(); ++k) name += (k ? "_" : "") + f[k];
      if (!run_cols.contains(name)) {
        db.exec("ALTER TABLE runs ADD " + quote(name) + " " + f.back());
        run_cols.insert(name);
      }
      pnames.push_back(name);
    }
    std::string pcols, pqs;
    for (const auto& n : pnames) {
      pcols += (pcols.empty() ? "" : ",") + quote(n);
      pqs += pqs.empty() ? "?" : ",?";
    }
    const long long nruns = in.count({"runs"}, "'N runs'");
    std::vector<std::string> run_ids;
    for (long long j = 0; j < nruns; ++j) {
      std::vector<std::optional<std::string>> v = {experiment_id, planner_id};
      for (const auto& x : split_runs(in.next(), "; ")) v.push_back(cell(x));
      if (v.size() != pnames.size()) in.fail(fmt::format("expected {} values", pnames.size() - 2));
      db.query("INSERT INTO runs (" + pcols + ") VALUES (" + pqs + ")", v);
      run_ids.push_back(std::to_string(db.last_id()));
    }
    std::string line = in.next();
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (line != ".") {  // progress properties
      const auto w = split_ws(line);
      if (w.size() < 2 || w[1] != "progress") in.fail("expected '.' or 'N progress properties for each run'");
      auto prog_cols = db.columns("progress");
      std::vector<std::string> gnames = {"runid"};
      for (long long j = 0, k = in.number(w[0], "progress properties"); j < k; ++j) {
        const auto f = split_ws(in.next());
        if (f.size() < 2) in.fail("expected 'NAME TYPE'");
        std::string name;
        for (std::size_t q = 0; q + 1 < f.size(); ++q) name += (q ? "_" : "") + f[q];
        if (!prog_cols.contains(name)) {
          db.exec("ALTER TABLE progress ADD " + quote(name) + " " + f.back());
          prog_cols.insert(name);
        }
        gnames.push_back(name);
      }
      std::string gcols, gqs;
      for (const auto& n : gnames) {
        gcols += (gcols.empty() ? "" : ",") + quote(n);
        gqs += gqs.empty() ? "?" : ",?";
      }
      const long long nprog = in.count({"runs"}, "'N runs'");
      for (long long j = 0; j < nprog; ++j) {
        if (static_cast<std::size_t>(j) >= run_ids.size()) in.fail("more progress runs than runs");
        for (const auto& sample : split_runs(in.next(), ";")) {
          std::vector<std::optional<std::string>> v = {run_ids[static_cast<std::size_t>(j)]};
          for (const auto& x : split_runs(sample, ",")) v.push_back(cell(x));
          // Duplicate time stamps are ignored, as the script does.
          db.query("INSERT OR IGNORE INTO progress (" + gcols + ") VALUES (" + gqs + ")", v);
        }
      }
      in.next();  // the planner's closing '.'
    }
  }
}

}  // namespace

void ompl_logs_to_sqlite(const std::vector<std::filesystem::path>& logs, const std::filesystem::path& db_path) {
  const std::filesystem::path tmp = db_path.string() + fmt::format(".tmp-{}", ::getpid());
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  try {
    {
      Db db(tmp);
      db.exec("PRAGMA FOREIGN_KEYS = ON");
      // ompl_benchmark_statistics.py's schema, verbatim.
      db.exec(R"(CREATE TABLE IF NOT EXISTS experiments
        (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
        totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
        version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
        date DATETIME, seed VARCHAR(24), setup TEXT);
        CREATE TABLE IF NOT EXISTS plannerConfigs
        (id INTEGER PRIMARY KEY AUTOINCREMENT,
        name VARCHAR(512) NOT NULL, settings TEXT);
        CREATE TABLE IF NOT EXISTS enums
        (name VARCHAR(512), value INTEGER, description TEXT,
        PRIMARY KEY (name, value));
        CREATE TABLE IF NOT EXISTS runs
        (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
        FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
        FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
        CREATE TABLE IF NOT EXISTS progress
        (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
        FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE))");
      db.exec("BEGIN");
      for (const auto& log : logs) read_log(db, log);
      // The views the script computes after reading (computeViews).
      const bool simplified = db.columns("runs").contains("simplification_time");
      const std::string s0 = std::string(R"(SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,
            solved, )") + (simplified ? "time + simplification_time" : "time") +
                             R"( AS total_time
            FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
            ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)";
      db.exec("CREATE VIEW IF NOT EXISTS bestPlannerConfigsPerExperiment AS SELECT plannerid, experimentid, "
              "MIN(avg_solved) AS avg_solved, avg_total_time FROM (SELECT plannerid, plannerName, experimentid, "
              "AVG(solved) AS avg_solved, AVG(total_time) AS avg_total_time FROM (" +
              s0 +
              ") GROUP BY plannerid, experimentid) GROUP BY plannerName, experimentid ORDER BY avg_solved DESC, "
              "avg_total_time ASC");
      db.exec("CREATE VIEW IF NOT EXISTS bestPlannerConfigs AS SELECT plannerid, MIN(avg_solved) AS avg_solved, "
              "avg_total_time FROM (SELECT plannerid, plannerName, AVG(solved) AS avg_solved, AVG(total_time) AS "
              "avg_total_time FROM (" +
              s0 + ") GROUP BY plannerid) GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC");
      db.exec("COMMIT");
    }
    std::filesystem::rename(tmp, db_path);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

}  // namespace ltlmp::sweep
