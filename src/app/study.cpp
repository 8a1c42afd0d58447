// csph study: runs one scene over the grid of values given with --vary (the product of the
// lists), each run a child `csph run` process in DIR/run_NNN/ (its normal outputs, no PNG
// frames, its log in DIR/logs/run_NNN.log), then writes DIR/study.csv (one row a run: the varied
// values, cost, status and each scene check's value and relative error), the same as a Markdown
// table in DIR/study.md, and DIR/study.png (the
// checks' |relative error| against wall time, log axes, the Pareto front marked). Each row also
// carries the run's health (run/study_health.h: escaped particles, overlap, energy error and
// created energy, warnings, "ok" or "fail: …"). A study over three or more values of
// resolution.h also writes DIR/convergence.csv (run/convergence.h: observed order, Richardson
// extrapolation and GCI of each check's value from the three finest completed runs of each group
// of the other axes' values) and prints it as a table at the end.
//
// Child processes give each run its own peak memory (VmHWM) and let --jobs N run N at once; a
// run that fails (unstable, crashed, killed) is a row with its status. --jobs N runs N at once
// with cores/N threads each; the default, one single-thread run a core, finished a study 8× faster
// than one two-thread run at a time on the shared 2-core machine (docs/accuracy.md, "Speed of a
// study").
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.h"
#include "io/dir_lock.h"
#include "io/files.h"
#include "run/checks.h"
#include "run/convergence.h"
#include "run/study_health.h"
#include "io/json_reader.h"
#include "scene/scene.h"

#ifdef CSPH_HAVE_RENDER
#include "render/tools.h"
#endif

extern char** environ;

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::atomic<int> g_study_signal{0};
void on_study_signal(int sig) { g_study_signal.store(sig); }

// One --vary option: a key and its values (JSON texts).
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

// Splits "V1,V2,…" at the commas outside brackets and quotes: "[0,10],[0,20]" is two values.
std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quoted) {
      if (ch == '\\' && i + 1 < text.size()) {
        cur += ch;
        cur += text[++i];
        continue;
      }
      if (ch == '"') quoted = false;
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == '[' || ch == '{') {
      ++depth;
    } else if (ch == ']' || ch == '}') {
      --depth;
    } else if (ch == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur += ch;
  }
  out.push_back(cur);
  return out;
}

Axis parse_vary(const std::string& option, const std::string& scene_path) {
  const auto eq = option.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == option.size())
    throw csph::SceneError(scene_path + ": --vary " + option + ": expected KEY=V1,V2,… (values JSON, as for --set)");
  Axis a{option.substr(0, eq), split_values(option.substr(eq + 1))};
  for (const auto& v : a.values) {
    if (!json::accept(v))
      throw csph::SceneError(scene_path + ": --vary " + a.key + ": expected JSON values (strings in quotes, e.g. " +
                             a.key + "='\"name\"'), got " + v);
  }
  return a;
}

// A varied value as a CSV cell: strings without their JSON quotes.
std::string value_text(const std::string& json_text) {
  const json v = json::parse(json_text);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

using csph::csv_cell;

std::string number_cell(const json& v) {
  if (!v.is_number()) return "";
  return csph::fmt17(v.get<double>());
}

struct Run {
  int index = 0;
  std::vector<std::string> values;  // one JSON text per axis
  fs::path dir, log;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point started;
  double wall_s = NAN;  // the child process, start to exit
  double cpu_s = NAN;   // its user + system CPU time
  int exit_code = 0;
  std::string status = "not run";
  std::string message;
  json summary;  // the run's summary.json, if it wrote one
};

std::string last_line_of(const fs::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

void launch(Run& r, const std::string& exe, const std::string& scene, const std::vector<std::string>& sets,
            const std::vector<Axis>& axes, int threads) {
  std::vector<std::string> args{exe, "run", scene, "--out", r.dir.string(), "--quiet", "--no-render"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  for (std::size_t a = 0; a < axes.size(); ++a) args.insert(args.end(), {"--set", axes[a].key + "=" + r.values[a]});
  if (threads > 0) args.insert(args.end(), {"--set", "threads=" + std::to_string(threads)});
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, r.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addclose(&fa, STDIN_FILENO);
  r.started = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&r.pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    r.pid = -1;
    r.status = "error";
    r.message = std::string("cannot start ") + exe + ": " + std::strerror(rc);
  }
}

void finish(Run& r, int wait_status, const rusage& usage) {
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.started).count();
  r.cpu_s = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  r.pid = -1;
  const fs::path summary = r.dir / "summary.json";
  std::ifstream in(summary);
  if (in) {
    try {
      r.summary = json::parse(in);
    } catch (const json::exception&) {
      r.summary = json();
    }
  }
  if (WIFSIGNALED(wait_status)) {
    r.exit_code = 128 + WTERMSIG(wait_status);
    r.status = "killed";
    r.message = std::string("killed by signal ") + strsignal(WTERMSIG(wait_status));
    return;
  }
  r.exit_code = WEXITSTATUS(wait_status);
  if (r.summary.is_object()) {
    r.status = r.summary.value("status", std::string("error"));
    r.message = r.summary.value("message", std::string());
  } else {
    r.status = r.exit_code == 2 ? "refused" : "error";
  }
  if (r.exit_code != 0 && r.message.empty()) r.message = last_line_of(r.log);
}

std::string seconds_text(double s) {
  char buf[32];
  if (!std::isfinite(s)) return "?";
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else std::snprintf(buf, sizeof buf, "%.1f min", s / 60.0);
  return buf;
}

// The checks' names over all runs, in the order the runs report them.
std::vector<std::string> check_names(const std::vector<Run>& runs) {
  std::vector<std::string> names;
  for (const auto& r : runs)
    if (r.summary.is_object() && r.summary.contains("checks"))
      for (const auto& c : r.summary["checks"]) {
        const std::string n = c.value("name", std::string());
        if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
      }
  return names;
}

const json* check_row(const Run& r, const std::string& name) {
  if (!r.summary.is_object() || !r.summary.contains("checks")) return nullptr;
  for (const auto& c : r.summary["checks"])
    if (c.value("name", std::string()) == name) return &c;
  return nullptr;
}

// max |relative error| over the checks of a completed run; NaN without any.
double max_abs_error(const Run& r, const std::vector<std::string>& names) {
  if (r.status != "completed") return NAN;
  double worst = NAN;
  for (const auto& n : names)
    if (const json* c = check_row(r, n); c && (*c)["relative_error"].is_number()) {
      const double e = std::abs((*c)["relative_error"].get<double>());
      worst = std::isnan(worst) ? e : std::max(worst, e);
    }
  return worst;
}

void write_study_csv(const fs::path& path, const std::vector<Axis>& axes, const std::vector<Run>& runs,
                     const std::vector<std::string>& names, const std::vector<double>& worst,
                     const std::vector<bool>& front) {
  std::ostringstream o;
  o << "run";
  for (const auto& a : axes) o << "," << csv_cell(a.key);
  o << ",status,exit_code,particles,steps,wall_s,cpu_s,particle_steps_per_s,peak_memory_MB,threads";
  for (const auto& n : names) o << "," << n << ".value," << n << ".relative_error";
  // The run-health columns come after the others (readers of older tables find theirs where
  // they were): run/study_health.h.
  o << ",max_abs_relative_error,pareto,message,escaped_max,debris_max,overlap_max_spacings,energy_error_max,"
       "energy_created,warnings,health\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    const json& s = r.summary.is_object() ? r.summary : json::object();
    o << r.dir.filename().string();
    for (const auto& v : r.values) o << "," << csv_cell(value_text(v));
    o << "," << r.status << "," << r.exit_code << "," << number_cell(s.value("particles", json())) << ","
      << number_cell(s.value("steps", json())) << "," << (std::isfinite(r.wall_s) ? csph::fmt17(r.wall_s) : "") << ","
      << (std::isfinite(r.cpu_s) ? csph::fmt17(r.cpu_s) : "") << ","
      << number_cell(s.value("particle_steps_per_second", json())) << ","
      << number_cell(s.value("peak_memory_MB", json())) << "," << number_cell(s.value("threads", json()));
    for (const auto& n : names) {
      const json* c = check_row(r, n);
      o << "," << (c ? number_cell((*c)["value"]) : "") << "," << (c ? number_cell((*c)["relative_error"]) : "");
    }
    o << "," << (std::isfinite(worst[k]) ? csph::fmt17(worst[k]) : "") << "," << (front[k] ? 1 : 0) << ","
      << csv_cell(r.message);
    const csph::RunHealth h = csph::run_health(s, r.status);
    const auto opt = [](const std::optional<double>& v) { return v ? csph::fmt17(*v) : std::string(); };
    o << "," << opt(h.escaped_max) << "," << opt(h.debris_max) << "," << opt(h.overlap_max_spacings) << ","
      << opt(h.energy_error_max) << "," << opt(h.energy_created) << "," << h.warnings << "," << csv_cell(h.health)
      << "\n";
  }
  csph::write_file_atomic(path.string(), o.str());
}

// DIR/study.md: the study as one Markdown table (a row a run: the varied values, its cost, each
// check's value with its relative error, the worst, the health; then the convergence table of a
// study over resolution.h), for docs that show a study:
// scripts/regen_tables.sh splices it between markers, so no such table is typed.
void write_study_md(const fs::path& path, const std::vector<Axis>& axes, const std::vector<Run>& runs,
                    const std::vector<std::string>& names, const std::vector<double>& worst,
                    const std::string& convergence_md) {
  std::ostringstream o;
  o << "|";
  for (const auto& a : axes) o << " " << a.key << " |";
  o << " particles | steps | wall s | CPU s |";
  for (const auto& n : names) o << " " << n << " |";
  o << " max err | health |\n|";
  for (std::size_t k = 0; k < axes.size() + 6 + names.size(); ++k) o << "---|";
  o << "\n";
  const auto num = [](const json& v, const char* f) {
    if (!v.is_number()) return std::string("—");
    char b[48];
    std::snprintf(b, sizeof b, f, v.get<double>());
    return std::string(b);
  };
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    const json& s = r.summary.is_object() ? r.summary : json::object();
    o << "|";
    for (const auto& v : r.values) o << " " << value_text(v) << " |";
    o << " " << num(s.value("particles", json()), "%.0f") << " | " << num(s.value("steps", json()), "%.0f") << " | "
      << num(std::isfinite(r.wall_s) ? json(r.wall_s) : json(), "%.0f") << " | "
      << num(std::isfinite(r.cpu_s) ? json(r.cpu_s) : json(), "%.0f") << " |";
    for (const auto& n : names) {
      const json* c = check_row(r, n);
      std::string cellv = c ? num((*c)["value"], "%.4g") : "—";
      if (c && (*c)["relative_error"].is_number()) {
        char b[32];
        std::snprintf(b, sizeof b, " (%+.1f %%)", 100.0 * (*c)["relative_error"].get<double>());
        cellv += b;
      }
      o << " " << cellv << " |";
    }
    char w[32] = "—";
    if (std::isfinite(worst[k])) std::snprintf(w, sizeof w, "%.1f %%", 100.0 * worst[k]);
    const std::string health = r.status == "completed" ? csph::run_health(s, r.status).health : r.status;
    o << " " << w << " | " << health << " |\n";
  }
  if (!convergence_md.empty())
    o << "\n## Convergence in resolution.h\n\nThe three finest completed runs of each group (Celik et al. 2008): "
         "observed order, Richardson extrapolation, fine-grid convergence index.\n\n"
      << convergence_md;
  csph::write_file_atomic(path.string(), o.str());
}

// The convergence verdict of a study over resolution.h (axis `h_axis`, three or more values):
// the runs grouped by the other axes' values; in each group, for each check's value, the three
// finest completed runs with a value (distinct h) through csph::grid_convergence (Celik et al.
// 2008, run/convergence.h). One row a group and check in DIR/convergence.csv; a short table on
// stderr unless quiet; returns the same as a Markdown table (for DIR/study.md).
std::string write_convergence(const fs::path& path, const std::vector<Axis>& axes, std::size_t h_axis,
                              const std::vector<Run>& runs, const std::vector<std::string>& names, bool quiet) {
  struct Group {
    std::vector<std::string> values;  // the other axes' JSON texts
    std::vector<std::size_t> runs;
  };
  std::vector<Group> groups;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    std::vector<std::string> key;
    for (std::size_t a = 0; a < axes.size(); ++a)
      if (a != h_axis) key.push_back(runs[k].values[a]);
    auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) { return x.values == key; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{key, {}});
    g->runs.push_back(k);
  }

  std::ostringstream o, table, md;
  md << "| group | check | observed order | extrapolated | GCI (fine) | verdict |\n|---|---|---|---|---|---|\n";
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (a != h_axis) o << csv_cell(axes[a].key) << ",";
  o << "metric,h1,h2,h3,f1,f2,f3,observed_order,extrapolated,gci_fine,verdict\n";
  const auto cell = [](double v) { return std::isfinite(v) ? csph::fmt17(v) : std::string(); };
  const auto short_num = [](double v) {
    char buf[32];
    if (!std::isfinite(v)) return std::string("-");
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return std::string(buf);
  };
  for (const auto& g : groups) {
    std::string group_text;
    for (std::size_t a = 0, i = 0; a < axes.size(); ++a)
      if (a != h_axis) group_text += (group_text.empty() ? "" : ", ") + axes[a].key + "=" + value_text(g.values[i++]);
    for (const auto& n : names) {
      // The group's completed runs with a finite h and a finite value of the check, finest first.
      std::vector<csph::GridValue> pts;
      for (std::size_t k : g.runs) {
        const Run& r = runs[k];
        if (r.status != "completed") continue;
        const json h = json::parse(r.values[h_axis], nullptr, false);
        const json* c = check_row(r, n);
        if (!h.is_number() || !c || !(*c)["value"].is_number()) continue;
        const double hv = h.get<double>(), fv = (*c)["value"].get<double>();
        if (std::isfinite(hv) && hv > 0 && std::isfinite(fv)) pts.push_back({hv, fv});
      }
      std::stable_sort(pts.begin(), pts.end(), [](const auto& x, const auto& y) { return x.h < y.h; });
      pts.erase(std::unique(pts.begin(), pts.end(), [](const auto& x, const auto& y) { return x.h == y.h; }), pts.end());
      csph::GridConvergence c;
      if (pts.size() >= 3) {
        try {
          c = csph::grid_convergence({pts[0], pts[1], pts[2]});
        } catch (const std::invalid_argument& e) {
          c.verdict = std::string("not converged: ") + e.what();
        }
      } else {
        double* hs[3] = {&c.h1, &c.h2, &c.h3};
        double* fs[3] = {&c.f1, &c.f2, &c.f3};
        for (std::size_t i = 0; i < pts.size(); ++i) *hs[i] = pts[i].h, *fs[i] = pts[i].value;
        c.verdict = "not converged: " + std::to_string(pts.size()) + " of the 3 completed runs at different h needed " +
                    (pts.size() == 1 ? "has" : "have") + " a value of " + n + ".value";
      }
      for (const auto& v : g.values) o << csv_cell(value_text(v)) << ",";
      o << n << ".value," << cell(c.h1) << "," << cell(c.h2) << "," << cell(c.h3) << "," << cell(c.f1) << ","
        << cell(c.f2) << "," << cell(c.f3) << "," << cell(c.observed_order) << "," << cell(c.extrapolated) << ","
        << cell(c.gci_fine) << "," << csv_cell(c.verdict) << "\n";
      char line[512];
      std::snprintf(line, sizeof line, "  %-28s p %-8s extrapolated %-11s GCI_fine %-9s %s\n",
                    ((group_text.empty() ? "" : group_text + ": ") + n).c_str(), short_num(c.observed_order).c_str(),
                    short_num(c.extrapolated).c_str(),
                    std::isfinite(c.gci_fine) ? (short_num(100.0 * c.gci_fine) + " %").c_str() : "-",
                    c.verdict.c_str());
      table << line;
      md << "| " << (group_text.empty() ? "—" : group_text) << " | " << n << " | " << short_num(c.observed_order)
         << " | " << short_num(c.extrapolated) << " | "
         << (std::isfinite(c.gci_fine) ? short_num(100.0 * c.gci_fine) + " %" : "—") << " | " << c.verdict << " |\n";
    }
  }
  csph::write_file_atomic(path.string(), o.str());
  if (quiet) return md.str();
  std::fprintf(stderr, "csph study: convergence in resolution.h (the three finest completed runs; Celik et al. 2008): %s\n",
               path.c_str());
  if (names.empty()) std::fprintf(stderr, "  no run reported a check value\n");
  std::fputs(table.str().c_str(), stderr);
  return md.str();
}

#ifdef CSPH_HAVE_RENDER
void draw_study(const fs::path& png, const std::vector<Run>& runs, const std::vector<std::string>& names,
                const std::vector<double>& worst, const std::vector<bool>& front) {
  csph::render::StudyPlot plot;
  for (const auto& n : names) {
    csph::render::StudySeries s{n, {}, {}};
    for (const auto& r : runs)
      if (const json* c = check_row(r, n); c && r.status == "completed" && (*c)["relative_error"].is_number()) {
        s.wall_s.push_back(r.wall_s);
        s.error.push_back(std::abs((*c)["relative_error"].get<double>()));
      }
    plot.checks.push_back(std::move(s));
  }
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (front[k]) {
      plot.front.wall_s.push_back(runs[k].wall_s);
      plot.front.error.push_back(worst[k]);
    }
  plot.front.name = "Pareto front (max |error| of the checks)";
  csph::render::plot_study(plot, png.string());
}
#endif

}  // namespace

int study_main(const std::string& scene_path, const std::vector<std::string>& varies,
               const std::vector<std::string>& sets, const std::string& out_dir, int jobs, bool quiet,
               const std::string& figure_format) {
  std::vector<Axis> axes;
  for (const auto& v : varies) axes.push_back(parse_vary(v, scene_path));
  if (axes.empty()) throw csph::SceneError(scene_path + ": --vary: expected at least one KEY=V1,V2,…");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  if (jobs == 0) jobs = int(cores);  // the default: one single-thread run a core
  if (jobs < 1) throw csph::SceneError(scene_path + ": --jobs: expected a positive number of runs at once");

  // The grid, first axis slowest; every point's scene checked before anything runs.
  std::vector<Run> runs;
  std::vector<std::size_t> idx(axes.size(), 0);
  const fs::path dir(out_dir);
  while (true) {
    Run r;
    r.index = int(runs.size());
    for (std::size_t a = 0; a < axes.size(); ++a) r.values.push_back(axes[a].values[idx[a]]);
    char name[32];
    std::snprintf(name, sizeof name, "run_%03d", r.index);
    r.dir = dir / name;
    r.log = dir / "logs" / (std::string(name) + ".log");
    std::vector<std::string> overrides = sets;
    for (std::size_t a = 0; a < axes.size(); ++a) overrides.push_back(axes[a].key + "=" + r.values[a]);
    try {
      (void)csph::load_scene(scene_path, overrides);
    } catch (const csph::SceneError& e) {
      std::string point;
      for (std::size_t a = 0; a < axes.size(); ++a) point += (a ? ", " : "") + axes[a].key + "=" + r.values[a];
      throw csph::SceneError(std::string(e.what()) + " (study grid point " + point + ")");
    }
    runs.push_back(std::move(r));
    std::size_t a = axes.size();
    while (a > 0 && ++idx[a - 1] == axes[a - 1].values.size()) idx[--a] = 0;
    if (a == 0) break;
  }

  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw csph::IoError(out_dir + ": exists and is not a directory; a study needs a new or empty one");
  fs::create_directories(dir, ec);
  if (ec) throw csph::IoError(out_dir + ": cannot create the output directory (" + ec.message() + ")");
  csph::DirLock lock(out_dir, "csph study");  // one writer: a second study into DIR is refused
  if (!csph::empty_but_lock(out_dir)) {
    lock.abandon();
    throw csph::IoError(out_dir + ": output directory exists and is not empty; a study needs a new or empty one");
  }
  fs::create_directories(dir / "logs", ec);
  if (ec) throw csph::IoError(out_dir + ": cannot create the output directory (" + ec.message() + ")");

  const std::string exe = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) throw csph::IoError("cannot find the csph executable (/proc/self/exe): " + ec.message());
  bool threads_given = false;
  for (const auto& s : sets) threads_given |= s.rfind("threads=", 0) == 0;
  for (const auto& a : axes) threads_given |= a.key == "threads";
  const int threads = threads_given ? 0 : int(std::max(1u, cores / unsigned(jobs)));

  std::signal(SIGINT, on_study_signal);
  std::signal(SIGTERM, on_study_signal);
  const bool tty = !quiet && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t next = 0, done = 0, failed = 0;
  std::vector<std::size_t> running;
  double last_print = -1.0;
  bool forwarded = false;
  while (next < runs.size() || !running.empty()) {
    const bool stopping = g_study_signal.load() != 0;
    while (!stopping && next < runs.size() && int(running.size()) < jobs) {
      Run& r = runs[next++];
      launch(r, exe, scene_path, sets, axes, threads);
      if (r.pid > 0) running.push_back(std::size_t(r.index));
      else { ++done; ++failed; }
    }
    if (stopping && !forwarded) {  // the runs not started stay "not run"; the running ones stop cleanly
      forwarded = true;
      next = runs.size();
      for (std::size_t k : running) kill(runs[k].pid, SIGTERM);  // (a terminal's Ctrl-C reached them already)
    }
    int st = 0;
    rusage usage{};
    const pid_t pid = wait4(-1, &st, WNOHANG, &usage);
    if (pid > 0) {
      for (auto it = running.begin(); it != running.end(); ++it)
        if (runs[*it].pid == pid) {
          finish(runs[*it], st, usage);
          if (runs[*it].status != "completed") ++failed;
          ++done;
          running.erase(it);
          break;
        }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (tty && (w - last_print > 1.0 || pid > 0)) {
      last_print = w;
      const double eta = done > 0 ? w / double(done) * double(runs.size() - done) : NAN;
      std::fprintf(stderr, "\r[csph study] %zu/%zu runs done%s, %zu running, %s elapsed, ETA %s      ", done,
                   runs.size(), failed ? (" (" + std::to_string(failed) + " not completed)").c_str() : "",
                   running.size(), seconds_text(w).c_str(), seconds_text(eta).c_str());
      std::fflush(stderr);
    }
  }
  if (tty) std::fprintf(stderr, "\n");

  const std::vector<std::string> names = check_names(runs);
  std::vector<double> worst, wall;
  for (const auto& r : runs) {
    worst.push_back(max_abs_error(r, names));
    wall.push_back(r.wall_s);
  }
  const std::vector<bool> front = csph::pareto_front(wall, worst);
  write_study_csv(dir / "study.csv", axes, runs, names, worst, front);
  std::size_t h_axis = axes.size();
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (axes[a].key == "resolution.h" && axes[a].values.size() >= 3) h_axis = a;
#ifdef CSPH_HAVE_RENDER
  if (std::any_of(worst.begin(), worst.end(), [](double e) { return std::isfinite(e); }))
    draw_study(dir / ("study." + figure_format), runs, names, worst, front);
  else if (!quiet)
    std::fprintf(stderr, "csph study: no completed run has a check value; study.%s not drawn\n", figure_format.c_str());
#else
  if (!quiet) std::fprintf(stderr, "csph study: built without the renderer; study.%s not drawn\n", figure_format.c_str());
#endif
  if (!quiet) {
    std::fprintf(stderr, "csph study: %zu runs, %zu completed; %s/study.csv\n", runs.size(), runs.size() - failed,
                 out_dir.c_str());
    for (const auto& r : runs)
      if (r.status != "completed")
        std::fprintf(stderr, "  %s: %s %s\n", r.dir.filename().c_str(), r.status.c_str(), r.message.c_str());
  }
  // The convergence verdict last, after the study's report: the table ends the output.
  std::string convergence_md;
  if (h_axis < axes.size()) convergence_md = write_convergence(dir / "convergence.csv", axes, h_axis, runs, names, quiet);
  write_study_md(dir / "study.md", axes, runs, names, worst, convergence_md);
  if (g_study_signal.load() != 0) return 128 + g_study_signal.load();
  return 0;
}

namespace csph::app {

void add_study_command(CLI::App& app, Action& action) {
  struct StudyArgs {
    std::string scene, out, figure = "png";
    std::vector<std::string> vary, sets;
    int jobs = 0;
    bool quiet = false;
  };
  auto st = std::make_shared<StudyArgs>();
  CLI::App* study = app.add_subcommand(
      "study", "Run a scene over a grid of values; DIR/study.csv (cost, check errors and health a run) and DIR/study.png");
  study->add_option("scene", st->scene, "Scene file; its \"checks\" give the accuracy metrics")->required();
  study->add_option("--vary", st->vary,
                    "KEY=V1,V2,…: values of one scene key (JSON, as for --set; commas inside [] or \"\"\n"
                    "stay in a value). Repeatable: the runs are the product of the lists.")
      ->required();
  study->add_option("--out,-o", st->out,
                    "Output directory (new or empty): DIR/run_NNN/, study.csv, study.png (and convergence.csv\n"
                    "when resolution.h is varied over three or more values)")
      ->required();
  study->footer(
      "study.csv: a row a run: run, the varied values, status, exit_code, particles, steps, wall_s, cpu_s,\n"
      "particle_steps_per_s, peak_memory_MB, threads, <check>.value and <check>.relative_error a check,\n"
      "max_abs_relative_error, pareto, message, then the run's health from its summary.json: escaped_max,\n"
      "debris_max, overlap_max_spacings, energy_error_max, energy_created, warnings and health: \"ok\" or\n"
      "\"fail: <reasons>\" when a completed run had escaped particles, an overlap past 1 particle spacing,\n"
      "an energy error past 1 % or created energy past 1 % of the initial (empty for a run not completed).\n"
      "csph plot --study DIR --fit refuses failing runs unless --keep-unhealthy.\n"
      "convergence.csv (--vary resolution.h with three or more values; runs grouped by the other axes'\n"
      "values): for each check's value, from the three finest completed runs of a group, the observed order\n"
      "p, the Richardson-extrapolated value and the fine-grid GCI (Celik et al., J. Fluids Eng. 130 (2008)\n"
      "078001), or \"not converged\" (oscillatory, no difference, p outside [0.5, 8]); printed at the end.");
  study->add_option("--set", st->sets, "Override a scene value for every run, as for run");
  study->add_option("--jobs,-j", st->jobs,
                    "Runs at once, the cores shared among them (default: as many as cores, one thread\n"
                    "each; measured 8x faster than one two-thread run at a time on the shared 2-core\n"
                    "machine, docs/accuracy.md)");
  study->add_flag("--quiet,-q", st->quiet, "No progress line or report");
  study->add_option("--figure", st->figure,
                    "Format of the error-against-cost figure DIR/study.<FORMAT>: png, or pdf/svg as vector\n"
                    "graphics (text stays text)")
      ->check(CLI::IsMember({"png", "pdf", "svg"}))
      ->capture_default_str()
      ->type_name("FORMAT");
  study->callback([st, &action] {
    action = [st] { return study_main(st->scene, st->vary, st->sets, st->out, st->jobs, st->quiet, st->figure); };
  });
}

}  // namespace csph::app
