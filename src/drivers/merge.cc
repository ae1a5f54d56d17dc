#include "drivers/merge.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "kinds/problem.h"
#include "io/yaml_reader.h"
#include "kinds/montecarlo_kind.h"

namespace antenna {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxFileBytes = std::size_t{1} << 31;

std::string ReadText(const std::filesystem::path& path, const std::string& dir) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw MergeError(dir + ": not a shard folder (no " + path.filename().string() + ")");
  if (size > kMaxFileBytes) throw MergeError(path.string() + ": larger than 2 GiB");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  if (!in && !in.eof()) throw MergeError(path.string() + ": cannot be read");
  return os.str();
}

struct Shard {
  std::string dir;
  json summary;
  int index = 0, count = 1;
  std::int64_t first = 0, end = 0;
};

// One CSV cell as a double (exactly as CsvExact wrote it).
double Cell(const std::string& cell, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v)) {
    throw MergeError(where + ": '" + Printable(cell) + "' is not a number");
  }
  return v;
}

// The code a summary was computed by: "antenna 0.1.0 (Release)".
std::string ToolOf(const json& tool) {
  return tool.at("name").get<std::string>() + " " + tool.at("version").get<std::string>() + " (" +
         tool.at("build_type").get<std::string>() + ")";
}

}  // namespace

void MarkAsShard(JobOutput* out, const Problem& problem, int index, int count) {
  if (!out->summary.is_object() || out->summary.contains("shard") || count != 1) return;
  if (out->summary.value("kind", "") != "montecarlo" || !out->summary.contains("uncertainty")) return;
  out->summary["shard"] = {{"index", index},
                           {"count", count},
                           {"first_member", 0},
                           {"end_member", out->summary["uncertainty"].value("members", std::int64_t{0})}};
  for (auto& file : out->files) {
    if (file.first == "summary.json") file.second = out->summary.dump(2) + "\n";
  }
  out->files.emplace_back("problem.yaml", problem.text);
}

bool ParseShard(const std::string& text, const char* slurm_task_id, int* index, int* count, std::string* error) {
  const auto whole = [](const std::string& t, long max, long* v) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos) return false;
    *v = std::strtol(t.c_str(), nullptr, 10);
    return *v <= max;
  };
  long k = 0, n = 0;
  const size_t slash = text.find('/');
  const std::string n_text = slash == std::string::npos ? text : text.substr(slash + 1);
  if (!whole(n_text, kMaxShards, &n) || n < 1) {
    *error = "expected K/N with 1 <= N <= 100000 (or N alone, with SLURM_ARRAY_TASK_ID), got '" + Printable(text) + "'";
    return false;
  }
  if (slash == std::string::npos) {
    if (!slurm_task_id) {
      *error = "N alone takes K from SLURM_ARRAY_TASK_ID, which is not set";
      return false;
    }
    if (!whole(slurm_task_id, kMaxShards, &k)) {
      *error = "SLURM_ARRAY_TASK_ID='" + Printable(slurm_task_id) + "' is not a shard index";
      return false;
    }
  } else if (!whole(text.substr(0, slash), kMaxShards, &k)) {
    *error = "expected K/N with whole numbers, got '" + Printable(text) + "'";
    return false;
  }
  if (k >= n) {
    *error = "shard K = " + std::to_string(k) + " must be below N = " + std::to_string(n) + " (K counts from 0)";
    return false;
  }
  *index = static_cast<int>(k);
  *count = static_cast<int>(n);
  return true;
}

MergedJob MergeShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw MergeError("merge: no shard folders given");
  if (dirs.size() > static_cast<size_t>(kMaxShards)) throw MergeError("merge: more than 100000 shard folders");
  std::vector<Shard> shards;
  std::string job_id, text, tool;
  const std::string merging_tool =
      ToolOf({{"name", "antenna"}, {"version", ANTENNA_VERSION}, {"build_type", ANTENNA_BUILD_TYPE}});
  for (const std::string& dir : dirs) {
    Shard s;
    s.dir = dir;
    try {
      s.summary = json::parse(ReadText(std::filesystem::path(dir) / "summary.json", dir));
    } catch (const json::exception& e) {
      throw MergeError(dir + "/summary.json: not valid JSON");
    }
    if (!s.summary.is_object() || s.summary.value("kind", "") != "montecarlo") {
      throw MergeError(dir + ": not a Monte Carlo shard (summary kind is not montecarlo)");
    }
    if (!s.summary.contains("shard") || !s.summary["shard"].is_object()) {
      throw MergeError(dir + ": not a shard (a whole run: its summary has no shard; run with --shard K/N)");
    }
    try {
      const json& sh = s.summary["shard"];
      s.index = sh.at("index").get<int>();
      s.count = sh.at("count").get<int>();
      s.first = sh.at("first_member").get<std::int64_t>();
      s.end = sh.at("end_member").get<std::int64_t>();
      const std::string id = s.summary.at("job_id").get<std::string>();
      if (job_id.empty()) {
        job_id = id;
      } else if (id != job_id) {
        throw MergeError(dir + ": a shard of another job (job_id " + id + "; the first folder's is " + job_id + ")");
      }
    } catch (const json::exception&) {
      throw MergeError(dir + "/summary.json: the shard fields are missing or malformed");
    }
    // Shards of other code are shards of another job: their members were
    // computed differently from each other's and from the nominal this
    // merge recomputes.
    std::string t_of;
    try {
      t_of = ToolOf(s.summary.at("tool"));
    } catch (const json::exception&) {
      throw MergeError(dir + "/summary.json: the tool that computed the shard (tool: name, version, build_type) is "
                       "missing or malformed");
    }
    if (tool.empty()) {
      tool = t_of;
      if (tool != merging_tool) {
        throw MergeError(dir + ": a shard of other code (computed by " + Printable(tool, 200) + "; this merge is " +
                         merging_tool + "); merge with the tool that ran the shards, or run them again");
      }
    } else if (t_of != tool) {
      throw MergeError(dir + ": a shard of other code (computed by " + Printable(t_of, 200) +
                       "; the first folder's by " + Printable(tool, 200) + ")");
    }
    if (s.summary.value("termination", "") == "time_limit") {
      throw MergeError(dir + ": this shard ended with time_limit and has no members; run it again");
    }
    const std::string t = ReadText(std::filesystem::path(dir) / "problem.yaml", dir);
    if (text.empty()) text = t;
    shards.push_back(std::move(s));
  }
  const int count = shards.front().count;
  std::vector<int> seen(static_cast<size_t>(count), -1);
  for (size_t i = 0; i < shards.size(); ++i) {
    const Shard& s = shards[i];
    if (s.count != count) {
      throw MergeError(s.dir + ": shard of " + std::to_string(s.count) + " (the first folder's is of " +
                       std::to_string(count) + ")");
    }
    if (s.index < 0 || s.index >= count) throw MergeError(s.dir + ": shard index out of range");
    if (seen[s.index] >= 0) {
      throw MergeError(s.dir + ": shard " + std::to_string(s.index) + " is given twice (also " +
                       shards[seen[s.index]].dir + ")");
    }
    seen[s.index] = static_cast<int>(i);
  }
  for (int k = 0; k < count; ++k) {
    if (seen[k] < 0) throw MergeError("merge: shard " + std::to_string(k) + " of " + std::to_string(count) + " is missing");
  }

  // The job, as the shards ran it.
  const json& first = shards.front().summary;
  std::vector<std::string> overrides;
  if (first.contains("overrides")) overrides = first["overrides"].get<std::vector<std::string>>();
  const Problem problem = ParseProblem(text, first.value("file", "problem.yaml"), overrides);
  if (JobId(problem) != job_id) throw MergeError(shards.front().dir + ": problem.yaml does not match the shard's job_id");
  MonteCarloJobInput input = std::get<MonteCarloJobInput>(problem.input);
  input.end_member = 0;  // the nominal and the gains only; the members come from the shards
  MonteCarloJobResult r = RunMonteCarloJob(problem.system, problem.variant, input);
  const std::int64_t total = input.uncertainty.Members();
  const int parameters = static_cast<int>(input.uncertainty.parameters.size());
  r.first_member = 0;
  r.members.assign(static_cast<size_t>(total), MemberOutcome{});
  r.wall_time_s = 0.0;
  r.threads = 1;
  int ranks = 1;
  for (int k = 0; k < count; ++k) {
    const Shard& s = shards[seen[k]];
    std::int64_t a, b;
    ShardSlice(total, k, count, &a, &b);
    if (s.first != a || s.end != b) throw MergeError(s.dir + ": its member slice does not match shard " + std::to_string(k));
    r.wall_time_s += s.summary.value("job_wall_time_s", 0.0);
    if (s.summary.contains("execution")) {
      r.threads = std::max(r.threads, s.summary["execution"].value("threads", 1));
      ranks = std::max(ranks, s.summary["execution"].value("ranks", 1));
    }
    if (b == a) continue;
    const std::string csv = ReadText(std::filesystem::path(s.dir) / "members.csv", s.dir);
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);  // header
    std::int64_t expect = a;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream ls(line);
      for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
      const int columns = parameters + (r.simulation ? 7 : 4);
      while (static_cast<int>(cells.size()) < columns) cells.emplace_back();
      const std::string where = s.dir + "/members.csv: member " + std::to_string(expect);
      if (static_cast<int>(cells.size()) != columns || Cell(cells[0], where) != static_cast<double>(expect)) {
        throw MergeError(where + ": the row does not belong to this shard");
      }
      MemberOutcome& m = r.members[static_cast<size_t>(expect)];
      const std::string& stable = cells[parameters + 1];
      if (!stable.empty()) {
        m.evaluated = true;
        m.stable = Cell(stable, where) != 0.0;
        m.slowest_decay_rate_per_s = Cell(cells[parameters + 2], where);
        m.least_damping_ratio = Cell(cells[parameters + 3], where);
      }
      if (r.simulation && !cells[parameters + 4].empty()) {
        m.simulated = true;
        m.peak_torque_Nm = Cell(cells[parameters + 4], where);
        m.saturated = Cell(cells[parameters + 5], where) != 0.0;
        if (!cells[parameters + 6].empty()) m.settling_time_s = Cell(cells[parameters + 6], where);
      }
      ++expect;
    }
    if (expect != b) throw MergeError(s.dir + "/members.csv: " + std::to_string(expect - a) + " rows, the shard has " +
                                      std::to_string(b - a) + " members");
  }
  double simulation_s = 0.0;
  for (const Shard& s : shards) {
    if (s.summary.contains("simulation")) {
      simulation_s += s.summary["simulation"].value("seconds_per_member_one_thread", 0.0) *
                      static_cast<double>(s.end - s.first);
    }
  }
  SummarizeMembers(&r, r.simulation);
  if (total > 0) r.simulation_s_per_member = simulation_s / static_cast<double>(total);
  MonteCarloExecution execution;
  execution.ranks = ranks;
  execution.merged_shards = count;
  MergedJob merged;
  merged.problem_name = problem.name;
  merged.plots = problem.plots;
  merged.output = FinishJobOutput(problem, MonteCarloOutcome(problem, input, r, execution), r.wall_time_s);
  return merged;
}

}  // namespace antenna
