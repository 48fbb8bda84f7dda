// The OMPL benchmark logs into Planner Arena's SQLite database
// (ompl_logs_to_sqlite, ompl_log.hpp); the writer is ompl_log.cpp.
#include <ltlmp/sweep/ompl_log.hpp>

#include <algorithm>
#include <fmt/core.h>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include <sqlite3.h>

namespace ltlmp::sweep {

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
  // INSERT [OR IGNORE] INTO table (columns) VALUES (values); returns the
  // new row's id.
  long long insert(const std::string& table, const std::vector<std::string>& columns,
                   const std::vector<std::optional<std::string>>& values, bool or_ignore = false) {
    std::string cols, qs;
    for (const auto& n : columns) {
      cols += (cols.empty() ? "" : ",") + quote(n);
      qs += qs.empty() ? "?" : ",?";
    }
    query(std::string(or_ignore ? "INSERT OR IGNORE" : "INSERT") + " INTO " + table + " (" + cols + ") VALUES (" +
              qs + ")",
          values);
    return last_id();
  }
  // Adds the column `name` of `type` to `table` unless `have` (the table's
  // columns, kept up to date) has it.
  void add_column(const std::string& table, std::set<std::string>& have, const std::string& name,
                  const std::string& type) {
    if (have.contains(name)) return;
    exec("ALTER TABLE " + table + " ADD " + quote(name) + " " + type);
    have.insert(name);
  }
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

// `count` lines "NAME... TYPE" (a run's or a progress sample's
// properties): each a column of `table` (added when new), its name
// appended to `names`.
void read_columns(Lines& in, Db& db, const std::string& table, long long count, std::vector<std::string>& names) {
  auto have = db.columns(table);
  for (long long j = 0; j < count; ++j) {
    const auto f = split_ws(in.next());
    if (f.size() < 2) in.fail("expected 'NAME TYPE'");
    std::string name;
    for (std::size_t k = 0; k + 1 < f.size(); ++k) name += (k ? "_" : "") + f[k];
    db.add_column(table, have, name, f.back());
    names.push_back(name);
  }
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
  auto cols = db.columns("experiments");
  auto sorted = props;
  std::sort(sorted.begin(), sorted.end());
  for (const auto& [name, vt] : sorted) db.add_column("experiments", cols, name, vt.second);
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
        db.insert("enums", {"name", "value", "description"}, {parts[0], std::to_string(j - 1), parts[j]});
  }
  std::vector<std::string> names = {"name", "totaltime", "timelimit", "memorylimit", "runcount", "version",
                                    "hostname", "cpuinfo", "date", "seed", "setup"};
  std::vector<std::optional<std::string>> vals = {expname, *total, *tl, *ml, std::to_string(runcount), version,
                                                  host, cpuinfo, date, *seed_word, setup};
  for (const auto& [name, vt] : props) {
    names.push_back(name);
    vals.emplace_back(vt.first);
  }
  const std::string experiment_id = std::to_string(db.insert("experiments", names, vals));

  const long long nplanners = in.count({"planners"}, "'N planners'");
  for (long long p = 0; p < nplanners; ++p) {
    const std::string planner = in.next();
    const long long ncommon = in.count({"common", "properties"}, "'N common properties'");
    std::string settings;
    for (long long j = 0; j < ncommon; ++j) settings += in.next() + "\n;";
    auto id = db.query("SELECT id FROM plannerConfigs WHERE (name=? AND settings=?)", {planner, settings});
    std::string planner_id;
    if (id.empty()) {
      planner_id = std::to_string(db.insert("plannerConfigs", {"name", "settings"}, {planner, settings}));
    } else {
      planner_id = id.front();
    }
    std::vector<std::string> pnames = {"experimentid", "plannerid"};
    const long long nprops = in.count({"properties", "for", "each", "run"}, "'N properties for each run'");
    read_columns(in, db, "runs", nprops, pnames);
    const long long nruns = in.count({"runs"}, "'N runs'");
    std::vector<std::string> run_ids;
    for (long long j = 0; j < nruns; ++j) {
      std::vector<std::optional<std::string>> v = {experiment_id, planner_id};
      for (const auto& x : split_runs(in.next(), "; ")) v.push_back(cell(x));
      if (v.size() != pnames.size()) in.fail(fmt::format("expected {} values", pnames.size() - 2));
      run_ids.push_back(std::to_string(db.insert("runs", pnames, v)));
    }
    std::string line = in.next();
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (line != ".") {  // progress properties
      const auto w = split_ws(line);
      if (w.size() < 2 || w[1] != "progress") in.fail("expected '.' or 'N progress properties for each run'");
      std::vector<std::string> gnames = {"runid"};
      read_columns(in, db, "progress", in.number(w[0], "progress properties"), gnames);
      const long long nprog = in.count({"runs"}, "'N runs'");
      for (long long j = 0; j < nprog; ++j) {
        if (static_cast<std::size_t>(j) >= run_ids.size()) in.fail("more progress runs than runs");
        for (const auto& sample : split_runs(in.next(), ";")) {
          std::vector<std::optional<std::string>> v = {run_ids[static_cast<std::size_t>(j)]};
          for (const auto& x : split_runs(sample, ",")) v.push_back(cell(x));
          // Duplicate time stamps are ignored, as the script does.
          db.insert("progress", gnames, v, /*or_ignore=*/true);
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
