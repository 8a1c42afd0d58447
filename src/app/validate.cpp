// csph validate: the validation matrix. Each case of a matrix file (configs/validation/
// matrix.json: a scene with referenced checks, the `--set`s that clear its numerical keys, and
// its `quick` and `full` sizes) is run as a `csph study` over the presets (--vary preset=…) into
// DIR/<case>/, and the studies are gathered into one table:
//   DIR/validation.csv  one row a check and preset: case, preset, status, health, particles,
//                       steps, particle_steps, wall_s, check, value, reference, relative_error,
//                       tolerance, pass
//   DIR/validation.md   the presets ranked by their worst |relative error| over every
//                       referenced check (a run that did not complete or failed its health
//                       counts as unbounded), their cost in particle-steps against the paper
//                       preset's, each case's worst error, and every check's error a preset
//   DIR/validation.png  (with the renderer) each case's worst error against its wall time, a
//                       series a preset: the map users choose a preset from
// Exit 0 when every run completed with its health "ok", 1 when every run completed but some
// failed their health, 3 when a run did not complete (unstable, crashed); bad input exits 2. The
// quick size's test requires every run to complete (0 or 1): the health failures it shows are
// the presets' known gaps (docs/known_gaps.md), not the matrix's.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "io/files.h"
#include "io/run_files.h"
#include "io/json_reader.h"
#include "scene/scene.h"

#ifdef CSPH_HAVE_RENDER
#include "render/tools.h"
#endif

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Case {
  std::string name, scene, what;
  std::vector<std::string> sets;  // both sizes, then the size's own
};

struct Matrix {
  std::vector<std::string> presets;
  std::vector<Case> cases;
};

std::vector<std::string> string_list(const json& j, const std::string& where) {
  std::vector<std::string> out;
  if (j.is_null()) return out;
  if (!j.is_array()) throw csph::SceneError(where + ": expected an array of strings");
  for (const auto& v : j) {
    if (!v.is_string()) throw csph::SceneError(where + ": expected an array of strings, got " + v.dump());
    out.push_back(v.get<std::string>());
  }
  return out;
}

Matrix read_matrix(const std::string& path, bool quick, const std::vector<std::string>& only) {
  const json doc = csph::parse_json_text(csph::read_regular_file(path, csph::kMaxTextFileBytes, "matrix"), path);
  if (!doc.is_object() || !doc.contains("cases") || !doc["cases"].is_array())
    throw csph::SceneError(path + ": cases: expected an array of cases");
  Matrix m;
  m.presets = doc.contains("presets") ? string_list(doc["presets"], path + ": presets") : csph::preset_names();
  for (const auto& p : m.presets)
    if (std::find(csph::preset_names().begin(), csph::preset_names().end(), p) == csph::preset_names().end())
      throw csph::SceneError(path + ": presets: expected names among paper, accurate, robust, fast, got \"" + p + "\"");
  const fs::path base = fs::path(path).parent_path();
  for (std::size_t k = 0; k < doc["cases"].size(); ++k) {
    const json& c = doc["cases"][k];
    const std::string where = path + ": cases." + std::to_string(k);
    if (!c.is_object() || !c.contains("name") || !c["name"].is_string() || !c.contains("scene") ||
        !c["scene"].is_string())
      throw csph::SceneError(where + ": expected an object with a \"name\" and a \"scene\"");
    Case cs;
    cs.name = c["name"].get<std::string>();
    if (cs.name.empty() || cs.name.find_first_of("/ ,\"") != std::string::npos)
      throw csph::SceneError(where + ".name: expected a name without slashes, spaces, commas or quotes");
    if (!only.empty() && std::find(only.begin(), only.end(), cs.name) == only.end()) continue;
    cs.scene = (base / c["scene"].get<std::string>()).lexically_normal().string();
    cs.what = c.value("what", std::string());
    cs.sets = string_list(c.value("set", json()), where + ".set");
    for (const auto& s : string_list(c.value(quick ? "quick" : "full", json()), where + (quick ? ".quick" : ".full")))
      cs.sets.push_back(s);
    m.cases.push_back(cs);
  }
  for (const auto& o : only)
    if (std::none_of(m.cases.begin(), m.cases.end(), [&](const Case& c) { return c.name == o; }))
      throw csph::SceneError(path + ": --cases: no case named \"" + o + "\"");
  return m;
}

double number_or_nan(const json& j) { return j.is_number() ? j.get<double>() : NAN; }

std::string cell(double v) { return std::isfinite(v) ? csph::fmt17(v) : ""; }

using csph::csv_cell;

std::string percent(double e) {
  if (!std::isfinite(e)) return "—";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f %%", 100.0 * e);
  return b;
}

// A preset's column heading: the default preset (the one a scene without "preset" runs) says so.
std::string column_title(const std::string& preset) {
  return preset == csph::kDefaultPreset ? preset + " (default)" : preset;
}

// One run of the matrix: a case under a preset.
struct Row {
  std::string case_name, preset, status, health;
  double particles = NAN, steps = NAN, wall_s = NAN;
  json checks = json::array();  // the run's summary.json "checks"
  double worst = NAN;           // largest |relative_error| of its referenced checks (∞: failed)
};


// A check's grid convergence under one preset (DIR/<case>/convergence.csv, --convergence).
struct Convergence {
  double order = NAN, gci = NAN;
  std::string verdict;
};

// DIR/validation.csv: one row a check and run (a run without checks: one row, the check's cells empty).
void write_validation_csv(const std::string& path, const std::vector<Row>& rows) {
  std::ostringstream csv;
  csv << "case,preset,status,health,particles,steps,particle_steps,wall_s,check,value,reference,relative_error,"
         "tolerance,pass\n";
  for (const Row& r : rows) {
    const std::string head = r.case_name + "," + r.preset + "," + r.status + "," + csv_cell(r.health) + "," +
                             cell(r.particles) + "," + cell(r.steps) + "," + cell(r.particles * r.steps) + "," +
                             cell(r.wall_s);
    if (r.checks.empty()) csv << head << ",,,,,,\n";
    for (const auto& ck : r.checks) {
      const json pass = ck.value("pass", json());
      csv << head << "," << csv_cell(ck.value("name", std::string())) << "," << cell(number_or_nan(ck.value("value", json())))
          << "," << cell(number_or_nan(ck.value("reference", json()))) << ","
          << cell(number_or_nan(ck.value("relative_error", json()))) << ","
          << cell(number_or_nan(ck.value("tolerance", json()))) << ","
          << (pass.is_boolean() ? (pass.get<bool>() ? "1" : "0") : "") << "\n";
    }
  }
  csph::write_file_atomic(path, csv.str());
}

// The "Every check" table of validation.md: a row a case's check, a column a preset (its relative
// error, or its value without a reference; with --convergence its GCI and order beside it).
void write_check_table(std::ostringstream& md, const Matrix& m, const std::vector<std::string>& columns,
                       const std::vector<Row>& rows, const std::map<std::string, Convergence>& conv,
                       bool convergence) {
  md << "\n## Every check\n\n"
     << "Relative error = (value − reference)/|reference|: for a negative reference (a compressive stress) "
        "+ is a smaller magnitude.\n\n"
     << (convergence ? "Each error is the finest run's (the case's h); beside it the fine-grid convergence index "
                       "and observed order p over h, √2 h and 2h (Celik et al. 2008; `csph study`'s convergence.csv), "
                       "or \"not converged\" with the order measured where it lies outside [0.5, 8] (or cannot be "
                       "measured: the values oscillate, or do not change).\n\n"
                     : "")
     << "| case | check | reference |";
  for (const auto& p : columns) md << " " << column_title(p) << " |";
  md << "\n|---|---|---|";
  for (std::size_t p = 0; p < columns.size(); ++p) md << "---|";
  md << "\n";
  for (const Case& c : m.cases) {
    std::vector<std::string> names;
    json refs = json::object();
    for (const Row& r : rows)
      if (r.case_name == c.name)
        for (const auto& ck : r.checks) {
          const std::string n = ck.value("name", std::string());
          if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
          refs[n] = ck.value("reference", json());
        }
    for (const auto& n : names) {
      char ref[32] = "—";
      if (refs[n].is_number()) std::snprintf(ref, sizeof ref, "%.5g", refs[n].get<double>());
      md << "| " << c.name << " | " << n << " | " << ref << " |";
      for (const auto& p : columns) {
        std::string s = "—";
        for (const Row& r : rows)
          if (r.case_name == c.name && r.preset == p)
            for (const auto& ck : r.checks)
              if (ck.value("name", std::string()) == n) {
                const double e = number_or_nan(ck.value("relative_error", json()));
                const double v = number_or_nan(ck.value("value", json()));
                char b[64];
                if (std::isfinite(e)) std::snprintf(b, sizeof b, "%+.1f %%", 100.0 * e);
                else if (std::isfinite(v)) std::snprintf(b, sizeof b, "%.4g", v);
                else std::snprintf(b, sizeof b, "no value");
                s = b;
                if (const auto g = conv.find(c.name + "/" + p + "/" + n); g != conv.end()) {
                  char q[96];
                  if (std::isfinite(g->second.gci))
                    std::snprintf(q, sizeof q, " (GCI %.1f %%, p %.2g)", 100.0 * g->second.gci, g->second.order);
                  else if (g->second.verdict.rfind("not converged", 0) == 0 && std::isfinite(g->second.order))
                    std::snprintf(q, sizeof q, " (not converged: p %.2g)", g->second.order);
                  else std::snprintf(q, sizeof q, " (%s)", g->second.verdict.rfind("not converged", 0) == 0
                                                                ? "not converged" : g->second.verdict.c_str());
                  s += q;
                }
              }
        md << " " << s << " |";
      }
      md << "\n";
    }
  }
}

}  // namespace

int validate_main(const std::string& matrix_path, bool quick, const std::string& out_dir,
                  const std::vector<std::string>& only, int jobs, bool quiet, bool reuse, bool convergence) {
  const Matrix m = read_matrix(matrix_path, quick, only);
  if (m.cases.empty()) throw csph::SceneError(matrix_path + ": expected at least one case");
  const fs::path dir(out_dir);
  std::error_code ec;
  if (!reuse && fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    throw csph::IoError(out_dir + ": exists and is not an empty directory; the matrix needs a new or empty one "
                                  "(or --reuse to gather the studies already in it)");
  fs::create_directories(dir, ec);
  if (ec) throw csph::IoError(out_dir + ": cannot create the output directory (" + ec.message() + ")");

  std::string vary = "preset=";
  for (std::size_t p = 0; p < m.presets.size(); ++p) vary += (p ? ",\"" : "\"") + m.presets[p] + "\"";
  std::vector<Row> rows;
  std::map<std::string, Convergence> conv;  // key case/preset/check
  for (const Case& c : m.cases) {
    if (!quiet) std::fprintf(stderr, "csph validate: %s (%s)\n", c.name.c_str(), c.what.c_str());
    const fs::path cdir = dir / c.name;
    // --convergence: each preset also at 2h and √2 h, the case's h the finest (its errors are
    // that run's); the study's convergence.csv gives each check's observed order and GCI.
    const double h0 = convergence ? csph::load_scene(c.scene, c.sets).h : NAN;
    std::vector<std::string> varies{vary};
    if (convergence)
      varies.push_back("resolution.h=" + csph::fmt17(2.0 * h0) + "," + csph::fmt17(std::sqrt(2.0) * h0) + "," +
                       csph::fmt17(h0));
    if (!(reuse && fs::exists(cdir / "study.csv", ec))) {
      const int rc = study_main(c.scene, varies, c.sets, cdir.string(), jobs, true, "png");
      if (rc != 0 && rc != 1) return rc;  // interrupted
    }
    if (convergence && fs::exists(cdir / "convergence.csv", ec)) {
      const csph::TextCsv cv = csph::read_text_csv((cdir / "convergence.csv").string());
      const long kp = cv.column("preset"), km = cv.column("metric"), ko = cv.column("observed_order"),
                 kg = cv.column("gci_fine"), kv = cv.column("verdict");
      if (kp >= 0 && km >= 0 && kv >= 0)
        for (const auto& r : cv.rows) {
          std::string metric = r[km];
          if (metric.size() > 6 && metric.compare(metric.size() - 6, 6, ".value") == 0) metric.resize(metric.size() - 6);
          Convergence g;
          g.verdict = r[kv];
          if (ko >= 0 && !r[ko].empty()) g.order = std::stod(r[ko]);
          if (kg >= 0 && !r[kg].empty()) g.gci = std::stod(r[kg]);
          conv[c.name + "/" + r[kp] + "/" + metric] = g;
        }
    }
    const csph::TextCsv study = csph::read_text_csv((cdir / "study.csv").string());
    const long kh0 = study.column("resolution.h");
    const long kr = study.column("run"), kp = study.column("preset"), ks = study.column("status"),
               kh = study.column("health"), kn = study.column("particles"), kt = study.column("steps"),
               kw = study.column("wall_s");
    if (kr < 0 || kp < 0 || ks < 0 || kh < 0)
      throw csph::IoError((cdir / "study.csv").string() + ": expected run, preset, status and health columns");
    for (const auto& r : study.rows) {
      if (convergence && kh0 >= 0 && !(std::abs(std::stod(r[kh0]) - h0) <= 1e-9 * h0)) continue;  // a coarser run
      Row row;
      row.case_name = c.name;
      row.preset = r[kp];
      row.status = r[ks];
      row.health = r[kh];
      const auto num = [&](long k) { return k >= 0 && !r[k].empty() ? std::stod(r[k]) : NAN; };
      row.particles = num(kn);
      row.steps = num(kt);
      row.wall_s = num(kw);
      json summary;
      try {
        summary = json::parse(csph::read_regular_file((cdir / r[kr] / "summary.json").string(),
                                                      csph::kMaxTextFileBytes, "summary"));
      } catch (const std::exception&) {
        summary = json::object();
      }
      if (summary.is_object() && summary.contains("checks") && summary["checks"].is_array())
        row.checks = summary["checks"];
      const bool healthy = row.status == "completed" && row.health == "ok";
      double worst = healthy ? 0.0 : INFINITY;
      bool any = false;
      for (const auto& ck : row.checks) {
        if (!ck.is_object() || !ck.contains("reference") || !ck["reference"].is_number()) continue;
        any = true;
        const double e = number_or_nan(ck.value("relative_error", json()));
        worst = std::max(worst, std::isfinite(e) ? std::abs(e) : INFINITY);
      }
      row.worst = any || !healthy ? worst : NAN;
      rows.push_back(row);
    }
  }

  write_validation_csv((dir / "validation.csv").string(), rows);

  // Per preset: the worst error over the matrix, its case, the cost.
  struct Total {
    double worst = 0.0, particle_steps = 0.0, wall_s = 0.0;
    double worst_finite = 0.0;  // over the cases with a bounded error
    std::string worst_case;
    int unhealthy = 0, runs = 0, unbounded = 0;
  };
  std::map<std::string, Total> totals;
  for (const Row& r : rows) {
    Total& t = totals[r.preset];
    ++t.runs;
    if (!(r.status == "completed" && r.health == "ok")) ++t.unhealthy;
    if (std::isfinite(r.particles * r.steps)) t.particle_steps += r.particles * r.steps;
    if (std::isfinite(r.wall_s)) t.wall_s += r.wall_s;
    if (!std::isnan(r.worst) && !(r.worst <= t.worst)) {
      t.worst = r.worst;
      t.worst_case = r.case_name;
    }
    if (std::isinf(r.worst)) ++t.unbounded;
    else if (std::isfinite(r.worst)) t.worst_finite = std::max(t.worst_finite, r.worst);
  }
  // Ranked by the worst error; where that is unbounded for several, by how many cases are
  // unbounded, then by the worst bounded error.
  std::vector<std::string> order = m.presets;
  std::stable_sort(order.begin(), order.end(), [&](const std::string& a, const std::string& b) {
    const Total &x = totals[a], &y = totals[b];
    if (x.unbounded != y.unbounded) return x.unbounded < y.unbounded;
    return x.worst_finite < y.worst_finite;
  });
  const double paper_cost = totals.count("paper") ? totals["paper"].particle_steps : NAN;
  // The recommended default: the smallest worst-case error at no more than twice the paper
  // preset's particle-steps (issue 33).
  std::string best;
  for (const auto& p : order)
    if (!std::isfinite(paper_cost) || totals[p].particle_steps <= 2.0 * paper_cost) {
      best = p;
      break;
    }

  // The columns of every table below: the default preset first, then the others as ranked.
  std::vector<std::string> columns;
  if (std::find(order.begin(), order.end(), csph::kDefaultPreset) != order.end()) columns.push_back(csph::kDefaultPreset);
  for (const auto& p : order)
    if (p != csph::kDefaultPreset) columns.push_back(p);
  std::ostringstream md;
  md << "# Validation matrix (" << (quick ? "quick" : "full") << " size)\n\n"
     << "Made by `csph validate" << (quick ? " --quick" : "") << "` from " << matrix_path
     << ". Worst |relative error| over each preset's referenced checks (a run that did not complete, "
        "failed its health or gave no value for a referenced check counts as unbounded, ∞); the presets "
        "ranked by it, then by how many cases are unbounded and the worst bounded error; cost in "
        "particle-steps, and against the paper preset's. The default preset's row and column come first.\n\n"
     << "| preset | rank | worst error | in | cases unbounded | worst bounded error | unhealthy runs | particle-steps | × paper | wall s |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : columns) {
    const Total& t = totals[p];
    const long rank = std::find(order.begin(), order.end(), p) - order.begin() + 1;
    std::string name = column_title(p);
    if (p == best) name += " (recommended)";
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %ld | %s | %s | %d | %s | %d of %d | %.3g | %.2f | %.1f |\n", name.c_str(),
                  rank, std::isfinite(t.worst) ? percent(t.worst).c_str() : "∞",
                  t.worst_case.c_str(), t.unbounded, percent(t.worst_finite).c_str(), t.unhealthy, t.runs,
                  t.particle_steps, std::isfinite(paper_cost) && paper_cost > 0 ? t.particle_steps / paper_cost : NAN,
                  t.wall_s);
    md << line;
  }
  md << "\nRecommended default (the smallest worst-case error at no more than 2× the paper preset's cost): **"
     << best << "**; the default preset (a scene without `\"preset\"`) is **" << csph::kDefaultPreset << "**"
     << (best == csph::kDefaultPreset ? "" : " — not the recommended one: src/scene/scene.h kDefaultPreset")
     << ".\n\n## Each case's worst error\n\n| case |";
  for (const auto& p : columns) md << " " << column_title(p) << " |";
  md << "\n|---|";
  for (std::size_t p = 0; p < columns.size(); ++p) md << "---|";
  md << "\n";
  for (const Case& c : m.cases) {
    md << "| " << c.name << " |";
    for (const auto& p : columns)
      for (const Row& r : rows)
        if (r.case_name == c.name && r.preset == p) {
          std::string s = std::isnan(r.worst) ? "(no reference)" : std::isfinite(r.worst) ? percent(r.worst) : "∞";
          if (r.health != "ok") s += " (" + (r.health.empty() ? r.status : r.health) + ")";
          md << " " << s << " |";
        }
    md << "\n";
  }
  write_check_table(md, m, columns, rows, conv, convergence);
  csph::write_file_atomic((dir / "validation.md").string(), md.str());

#ifdef CSPH_HAVE_RENDER
  csph::render::StudyPlot plot;
  for (const auto& p : m.presets) {
    csph::render::StudySeries s;
    s.name = p;
    for (const Row& r : rows)
      if (r.preset == p && std::isfinite(r.worst) && std::isfinite(r.wall_s)) {
        s.wall_s.push_back(r.wall_s);
        s.error.push_back(r.worst);
      }
    plot.checks.push_back(s);
  }
  try {
    csph::render::plot_study(plot, (dir / "validation.png").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csph validate: validation.png not drawn: %s\n", e.what());
  }
#endif

  int unhealthy = 0, incomplete = 0;
  for (const Row& r : rows) {
    incomplete += r.status != "completed";
    unhealthy += r.status == "completed" && r.health != "ok";
  }
  if (!quiet) {
    std::fputs(md.str().substr(0, md.str().find("\n## ")).c_str(), stderr);
    std::fprintf(stderr, "\ncsph validate: %zu runs, %d not completed, %d completed unhealthy; %s/validation.md\n",
                 rows.size(), incomplete, unhealthy, out_dir.c_str());
  }
  return incomplete > 0 ? 3 : unhealthy > 0 ? 1 : 0;
}

namespace csph::app {

void add_validate_command(CLI::App& app, Action& action) {
  struct ValidateArgs {
    std::string matrix = "configs/validation/matrix.json", out;
    std::vector<std::string> cases;
    bool quick = false, quiet = false, reuse = false, convergence = false;
    int jobs = 0;
  };
  auto st = std::make_shared<ValidateArgs>();
  CLI::App* validate = app.add_subcommand(
      "validate", "The validation matrix: each case under each preset; DIR/validation.md, .csv and .png");
  validate->add_option("--out,-o", st->out, "Output directory (new or empty): DIR/<case>/ (a study each), "
                                                 "validation.csv, validation.md, validation.png")
      ->required();
  validate->add_flag("--quick", st->quick,
                     "The matrix's quick size (coarse, seconds a run: the default test suite's); else its full size");
  validate->add_option("--matrix", st->matrix, "The matrix file (cases, their scenes and sizes)")
      ->capture_default_str();
  validate->add_option("--cases", st->cases, "Only these cases (names in the matrix file)")->delimiter(',');
  validate->add_option("--jobs,-j", st->jobs, "Runs at once, as for study (default: one single-thread run a core)");
  validate->add_flag("--quiet,-q", st->quiet, "No report");
  validate->add_flag("--convergence", st->convergence,
                     "Each preset also at 2h and sqrt(2) h: beside each error its grid convergence index and observed\n"
                     "order, or \"not converged\" (three times the runs)");
  validate->add_flag("--reuse", st->reuse, "Gather the studies DIR/<case>/ already holds; run only the missing cases");
  validate->footer(
      "Each case is a csph study over the presets of the matrix file (DIR/<case>/study.csv, health and all).\n"
      "validation.md ranks the presets by their worst |relative error| over every referenced check (a run\n"
      "not completed or unhealthy counts as unbounded) with their cost against the paper preset's, and\n"
      "names the recommended default: the smallest worst error at no more than 2x the paper's cost.\n"
      "Exit 0 when every run completed healthy, 1 when all completed but some are unhealthy, 3 when a run\n"
      "did not complete (docs/accuracy.md, the validation matrix).");
  validate->callback([st, &action] {
    action = [st] {
      return validate_main(st->matrix, st->quick, st->out, st->cases, st->jobs, st->quiet, st->reuse, st->convergence);
    };
  });
}

}  // namespace csph::app
