// plot: `csph plot` — history.csv columns of one or more runs as a line chart drawn off-screen
// with VTK's charts, or a field along the axis at one time (profile mode), optionally with the
// 1D elastic-wave theory of the symmetric rod impact (rod_theory.h), or a study.csv column
// against a varied key (study mode), optionally with the Recht–Ipson fit (run/ballistic.h).
#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkBrush.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "render/offscreen_window.h"
#include "render/rod_theory.h"
#include "render/text_style.h"
#include "render/tools.h"

namespace csph::render {

namespace fs = std::filesystem;

ColumnUnit column_unit(const std::string& column) {
  static const std::array<std::tuple<const char*, const char*, double>, 5> suffixes{
      {{"_mps", "m/s", 1.0},
       {"_Pa", "MPa", 1e-6},
       {"_N", "N", 1.0},
       {"_J", "J", 1.0},
       {"_s", "\xC2\xB5s", 1e6}}};
  for (const auto& [suffix, unit, scale] : suffixes) {
    const std::string s(suffix);
    if (column.size() > s.size() && column.compare(column.size() - s.size(), s.size(), s) == 0)
      return {column.substr(0, column.size() - s.size()), unit, scale};
  }
  return {column, "", 1.0};
}

namespace {

// Colour-blind-safe line colours (Wong, Nature Methods 8:441, 2011).
constexpr std::array<std::array<unsigned char, 3>, 7> kLineColors{
    {{0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {204, 121, 167}, {230, 159, 0}, {86, 180, 233}, {0, 0, 0}}};

// Theory curves: black, dashed, over the data.
constexpr std::array<unsigned char, 3> kTheoryColor{0, 0, 0};

std::string generic_quantity(const std::string& unit) {
  if (unit == "m/s") return "velocity";
  if (unit == "MPa") return "stress";
  if (unit == "N") return "force";
  if (unit == "J") return "energy";
  if (unit == "\xC2\xB5s") return "time";
  return "value";
}

std::string axis_title(const std::string& quantity, const std::string& unit) {
  return unit.empty() ? quantity : quantity + " [" + unit + "]";
}

// A number under `key` in `obj`, or in one of its direct sub-objects (e.g. an "elastic" block).
std::optional<double> find_number(const nlohmann::json& obj, const std::string& key) {
  if (!obj.is_object()) return std::nullopt;
  if (obj.contains(key) && obj[key].is_number()) return obj[key].get<double>();
  for (const auto& [k, v] : obj.items())
    if (v.is_object() && v.contains(key) && v[key].is_number()) return v[key].get<double>();
  return std::nullopt;
}

// One rod of the scene, as the 1D theory needs it.
struct TheoryRod {
  std::string name;
  rod1d::RodImpact impact;
  std::optional<double> face_z;  // axial coordinate of the impact face at t = 0, m
};

// The two rods of a symmetric impact and which rod each probe samples.
struct RodScene {
  std::vector<TheoryRod> rods;
  std::map<std::string, std::size_t> probe_rod;  // probe name → index in rods
  std::string contact_method;                    // scene.json contact.method, "" if absent

  // The rod behind history columns "probe.<name>.…": the probe's body, else a body so named.
  const TheoryRod* rod_for(const std::string& probe) const {
    if (const auto it = probe_rod.find(probe); it != probe_rod.end()) return &rods[it->second];
    return rod_named(probe);
  }
  const TheoryRod* rod_named(const std::string& body) const {
    for (const auto& r : rods)
      if (r.name == body) return &r;
    return nullptr;
  }
  // Rods that separate after 2L/c: contact by CSPH (or a scene that does not say).
  bool separates() const { return contact_method != "rsph" && contact_method != "none"; }
};

// Reads the two-rod symmetric impact from DIR/scene.json (see `csph plot --help`).
RodScene rod_scene(const std::string& dir) {
  const fs::path path = fs::path(dir) / "scene.json";
  if (!fs::exists(path))
    throw std::runtime_error("--theory rod1d reads the rods from " + path.string() +
                             ", which cannot be opened");
  const nlohmann::json j = csph::read_json_file(csph::path_in_run_dir(dir, "scene.json", dir), "scene");
  const auto fail = [&](const std::string& why) {
    return std::runtime_error("--theory rod1d: " + path.string() + ": " + why);
  };
  if (!j.contains("bodies") || !j["bodies"].is_array() || j["bodies"].size() != 2)
    throw fail("needs exactly two bodies (the two rods)");
  const auto& materials = j.contains("materials") ? j["materials"] : nlohmann::json();
  const auto material = [&](const nlohmann::json& body) -> nlohmann::json {
    const std::string name =
        body.contains("material") && body["material"].is_string() ? body["material"].get<std::string>() : "";
    if (materials.is_object()) {
      if (materials.contains(name)) return materials[name];
      if (name.empty() && materials.size() == 1) return materials.begin().value();
    } else if (materials.is_array()) {
      for (const auto& m : materials)
        if (m.contains("name") && m["name"] == name) return m;
      if (name.empty() && materials.size() == 1) return materials[0];
    }
    throw fail("no material '" + name + "' in materials");
  };
  const auto& b0 = j["bodies"][0];
  if (!b0.contains("velocity") || !b0["velocity"].is_array() || b0["velocity"].size() < 2 ||
      !b0["velocity"][1].is_number())
    throw fail("bodies[0].velocity must be [v_r, v_z]");
  const double v = std::abs(b0["velocity"][1].get<double>());
  std::vector<TheoryRod> rods;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& b = j["bodies"][k];
    TheoryRod r;
    r.name = b.contains("name") && b["name"].is_string() ? b["name"].get<std::string>()
                                                         : "body" + std::to_string(k);
    const auto length = b.contains("shape") ? find_number(b["shape"], "length") : std::nullopt;
    if (!length || *length <= 0)
      throw fail("bodies[" + std::to_string(k) + "].shape.length must be a positive number");
    const nlohmann::json m = material(b);
    const auto e = find_number(m, "youngs_modulus");
    const auto rho = find_number(m, "density");
    if (!e || !rho || *e <= 0 || *rho <= 0)
      throw fail("material of bodies[" + std::to_string(k) + "] needs positive youngs_modulus and density");
    if (!b.contains("velocity") || !b["velocity"].is_array() || b["velocity"].size() < 2 ||
        !b["velocity"][1].is_number())
      throw fail("bodies[" + std::to_string(k) + "].velocity must be [v_r, v_z]");
    const double vz = b["velocity"][1].get<double>();
    r.impact = {*length, rod1d::bar_speed(*e, *rho), *rho, v, vz < 0 ? -1.0 : 1.0};
    const auto& shape = b["shape"];
    if (shape.contains("center") && shape["center"].is_array() && shape["center"].size() >= 2 &&
        shape["center"][1].is_number())
      r.face_z = shape["center"][1].get<double>() + r.impact.direction * 0.5 * *length;
    rods.push_back(r);
  }
  const auto& a = rods[0].impact;
  const auto& b = rods[1].impact;
  if (std::abs(a.length_m - b.length_m) > 1e-9 * a.length_m ||
      std::abs(a.bar_speed_mps - b.bar_speed_mps) > 1e-9 * a.bar_speed_mps ||
      std::abs(std::abs(j["bodies"][1]["velocity"][1].get<double>()) - v) > 1e-9 * std::max(v, 1e-30) ||
      a.direction == b.direction)
    throw fail(
        "the 1D theory is for two equal rods (same length and material) meeting at equal and opposite "
        "speeds");
  RodScene scene{rods, {}, ""};
  if (j.contains("contact") && j["contact"].is_object() && j["contact"].contains("method") &&
      j["contact"]["method"].is_string())
    scene.contact_method = j["contact"]["method"].get<std::string>();
  if (j.contains("probes") && j["probes"].is_array())
    for (const auto& p : j["probes"]) {
      if (!p.contains("name") || !p["name"].is_string() || !p.contains("body")) continue;
      const auto& pb = p["body"];
      for (std::size_t k = 0; k < rods.size(); ++k)
        if ((pb.is_string() && pb.get<std::string>() == rods[k].name) ||
            (pb.is_number_integer() && pb.get<long>() == long(k)))
          scene.probe_rod[p["name"].get<std::string>()] = k;
    }
  return scene;
}

// The probe name in a column "probe.<name>.<suffix>", or "" if the column is not that.
std::string probe_of(const std::string& column, const std::string& suffix) {
  const std::string head = "probe.", tail = "." + suffix;
  if (column.size() <= head.size() + tail.size() || column.rfind(head, 0) != 0 ||
      column.compare(column.size() - tail.size(), tail.size(), tail) != 0)
    return "";
  return column.substr(head.size(), column.size() - head.size() - tail.size());
}

// The body name in a column "<body>.<suffix>" (not a probe column), or "".
std::string body_of(const std::string& column, const std::string& suffix) {
  const std::string tail = "." + suffix;
  if (column.size() <= tail.size() || column.rfind("probe.", 0) == 0 ||
      column.compare(column.size() - tail.size(), tail.size(), tail) != 0)
    return "";
  return column.substr(0, column.size() - tail.size());
}

enum class TheoryKind { mid_velocity, mid_stress, mean_velocity };

// Theory curve over [t0, t1]: vertical steps at the wave arrivals of the mid-length values;
// corners at 0 and 2L/c of the mean velocity.
void theory_curve(const rod1d::RodImpact& r, TheoryKind kind, double t0, double t1, std::vector<double>& ts,
                  std::vector<double>& vs) {
  const auto f = [&](double t) {
    switch (kind) {
      case TheoryKind::mid_stress: return rod1d::mid_axial_stress(r, t);
      case TheoryKind::mean_velocity: return rod1d::mean_velocity(r, t);
      default: return rod1d::mid_velocity(r, t);
    }
  };
  ts = {t0};
  vs = {f(t0)};
  if (kind == TheoryKind::mean_velocity) {
    for (double b : {0.0, rod1d::contact_time(r)})
      if (b > t0 && b < t1) {
        ts.push_back(b);
        vs.push_back(f(b));
      }
  } else {
    for (double b : {rod1d::arrival_time(r), rod1d::release_time(r)})
      if (b > t0 && b < t1) {
        ts.push_back(b);
        vs.push_back(vs.back());
        ts.push_back(b);
        vs.push_back(f(b));
      }
  }
  ts.push_back(t1);
  vs.push_back(f(t1));
}

vtkPlot* add_line(vtkChartXY* chart, const std::string& name, const std::vector<double>& x,
                  const std::vector<double>& y, double xs, double ys, const std::array<unsigned char, 3>& rgb,
                  bool dashed, bool points = false) {
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> xa, ya;
  xa->SetName("x");
  ya->SetName(name.c_str());
  xa->SetNumberOfValues(static_cast<vtkIdType>(x.size()));
  ya->SetNumberOfValues(static_cast<vtkIdType>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    xa->SetValue(static_cast<vtkIdType>(i), x[i] * xs);
    ya->SetValue(static_cast<vtkIdType>(i), y[i] * ys);
  }
  table->AddColumn(xa);
  table->AddColumn(ya);
  vtkPlot* line = chart->AddPlot(points ? vtkChart::POINTS : vtkChart::LINE);
  line->SetInputData(table, 0, 1);
  line->SetColor(rgb[0], rgb[1], rgb[2], 255);
  line->SetWidth(dashed ? 2.0f : 2.5f);
  line->SetLabel(name);
  if (dashed) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
  if (auto* pp = vtkPlotPoints::SafeDownCast(line); pp && points) {
    pp->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    pp->SetMarkerSize(5.0f);
  }
  return line;
}

// Data extent of the lines on one axis.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(const std::vector<double>& v, double scale) {
    for (double x : v)
      if (std::isfinite(x)) {
        lo = std::min(lo, x * scale);
        hi = std::max(hi, x * scale);
      }
  }
};

// Axis range padded by 5 % and rounded out to tick multiples, so that no line runs along
// the plot's frame.
void set_padded_range(vtkAxis* axis, const Extent& e) {
  if (!(e.hi >= e.lo)) return;
  double lo = e.lo, hi = e.hi;
  const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(std::abs(hi), 1.0) * 0.1;
  lo -= pad;
  hi += pad;
  const auto ticks = nice_ticks(lo, hi);
  if (ticks.size() >= 2) {
    const double step = ticks[1] - ticks[0];
    lo = std::floor(lo / step + 1e-9) * step;
    hi = std::ceil(hi / step - 1e-9) * step;
  }
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(lo, hi);
}

// The range asked for with --yrange, if any.
void set_fixed_range(vtkAxis* axis, const std::optional<std::array<double, 2>>& range) {
  if (!range) return;
  if (!((*range)[1] > (*range)[0]) || !std::isfinite((*range)[0]) || !std::isfinite((*range)[1]))
    throw std::runtime_error("--yrange MIN MAX needs MIN < MAX");
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange((*range)[0], (*range)[1]);
}

void style_axis(vtkAxis* axis, const std::string& title, int font) {
  axis->SetTitle(title);
  style_text(axis->GetTitleProperties(), font);
  style_text(axis->GetLabelProperties(), static_cast<int>(0.85 * font));
}

// Legend placement inside the plot area from "top-right", "bottom-left", "top", ….
void place_legend(vtkChartXY* chart, const std::string& where, int font) {
  static const std::map<std::string, std::pair<int, int>> places{
      {"top-right", {vtkChartLegend::RIGHT, vtkChartLegend::TOP}},
      {"top-left", {vtkChartLegend::LEFT, vtkChartLegend::TOP}},
      {"top", {vtkChartLegend::CENTER, vtkChartLegend::TOP}},
      {"bottom-right", {vtkChartLegend::RIGHT, vtkChartLegend::BOTTOM}},
      {"bottom-left", {vtkChartLegend::LEFT, vtkChartLegend::BOTTOM}},
      {"bottom", {vtkChartLegend::CENTER, vtkChartLegend::BOTTOM}}};
  const auto it = places.find(where);
  if (it == places.end())
    throw std::runtime_error("--legend '" + where +
                             "' is not one of top-right, top-left, top, bottom-right, bottom-left, bottom");
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(it->second.first);
  chart->GetLegend()->SetVerticalAlignment(it->second.second);
  style_text(chart->GetLegend()->GetLabelProperties(), static_cast<int>(0.8 * font));
  chart->GetLegend()->GetBrush()->SetColor(255, 255, 255, 230);
}

// A chart on an off-screen window, white background.
struct ChartWindow {
  OffscreenWindow window;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkChartXY> chart;
  vtkNew<vtkContextActor> actor;
  ChartWindow(int w, int h) : window(w, h) {
    ren->SetBackground(1, 1, 1);
    window.vtk_window()->AddRenderer(ren);
    actor->GetScene()->AddItem(chart);
    actor->GetScene()->SetRenderer(ren);
    ren->AddActor(actor);
  }
};

void set_title(vtkChartXY* chart, const std::string& title, int font) {
  if (title.empty()) return;
  chart->SetTitle(title);
  style_text(chart->GetTitleProperties(), font);
}

std::vector<std::string> effective_dirs(const PlotOptions& o) {
  if (!o.dirs.empty()) return o.dirs;
  if (!o.dir.empty()) return {o.dir};
  throw std::runtime_error("plot needs a run directory");
}

// "name" in DIR/scene.json, or "" if there is none.
std::string scene_name(const std::string& dir) {
  const fs::path path = fs::path(dir) / "scene.json";
  if (!fs::exists(path)) return "";
  const nlohmann::json j = csph::read_json_file(csph::path_in_run_dir(dir, "scene.json", dir), "scene");
  return j.is_object() && j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : "";
}

std::string dir_name(const std::string& dir) {
  const fs::path p = fs::weakly_canonical(fs::path(dir));
  const std::string n = p.filename().string();
  return n.empty() ? dir : n;
}

// Assigns `fallback(i)` to every entry whose name is shared with another entry.
template <class Fallback>
void separate_duplicates(std::vector<std::string>& names, Fallback fallback) {
  std::map<std::string, int> count;
  for (const auto& n : names) ++count[n];
  for (std::size_t i = 0; i < names.size(); ++i)
    if (count[names[i]] > 1) names[i] = fallback(i);
}

std::string format_time_us(double t) {
  std::ostringstream o;
  o << std::setprecision(4) << t * 1e6 << " \xC2\xB5s";
  return o.str();
}

// A theory line, drawn once however many runs share it.
struct TheoryLine {
  std::string what;  // column or field
  std::string run;   // label of the (first) run it belongs to
  int corner = 0;
  std::vector<double> x, y;
  double xs = 1.0, ys = 1.0;
};

// Draws each distinct theory line once. A single line is labelled "1D theory"; several are
// labelled "<what> (1D theory)" by the first column or field they belong to, with the run's
// label in front where runs disagree on one column. `one_entry` keeps a single legend entry.
void draw_theory(vtkChartXY* chart, const std::vector<TheoryLine>& lines, bool one_entry) {
  std::vector<const TheoryLine*> unique;
  for (const auto& l : lines)
    if (std::none_of(unique.begin(), unique.end(), [&](const TheoryLine* u) {
          return u->corner == l.corner && u->x == l.x && u->y == l.y && u->xs == l.xs && u->ys == l.ys;
        }))
      unique.push_back(&l);
  std::map<std::string, int> per_what;
  for (const auto* u : unique) ++per_what[u->what];
  bool first = true;
  for (const auto* u : unique) {
    const std::string label = one_entry || unique.size() == 1
                                  ? "1D theory"
                                  : (per_what[u->what] > 1 ? u->run + ": " : "") + u->what + " (1D theory)";
    vtkPlot* t = add_line(chart, label, u->x, u->y, u->xs, u->ys, kTheoryColor, true);
    chart->SetPlotCorner(t, u->corner);
    if (one_entry && !first) t->SetLegendVisibility(false);
    first = false;
  }
}

// Refuses an output path whose directory does not exist (before any drawing).
void check_out_dir(const std::string& path, const char* what) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw std::runtime_error(std::string(what) + " " + path + ": no directory " + parent.string());
}

}  // namespace

std::vector<std::string> run_labels(const std::vector<std::string>& dirs, const std::vector<std::string>& labels) {
  if (!labels.empty()) {
    if (labels.size() != dirs.size())
      throw std::runtime_error("--label given " + std::to_string(labels.size()) + " times for " +
                               std::to_string(dirs.size()) + " run directories (give one per directory)");
    return labels;
  }
  std::vector<std::string> names;
  for (const auto& d : dirs) {
    const std::string n = scene_name(d);
    names.push_back(n.empty() ? dir_name(d) : n);
  }
  separate_duplicates(names, [&](std::size_t i) { return dir_name(dirs[i]); });
  separate_duplicates(names, [&](std::size_t i) { return dirs[i]; });
  return names;
}

std::string plot_history(const PlotOptions& o) {
  if (!o.study.empty()) return plot_study_column(o).out;
  if (o.profile_at_s) return plot_profile(o);
  if (o.y.empty()) throw std::runtime_error("plot needs at least one --y COLUMN");
  if (!o.theory.empty() && o.theory != "rod1d")
    throw std::runtime_error("unknown --theory '" + o.theory + "' (known: rod1d)");
  const std::vector<std::string> dirs = effective_dirs(o);
  const std::vector<std::string> labels = run_labels(dirs, o.labels);
  const bool several = dirs.size() > 1 || !o.labels.empty();

  std::vector<History> histories;
  for (const auto& dir : dirs) {
    const fs::path csv = fs::path(dir) / "history.csv";
    History h = read_history_csv(csph::path_in_run_dir(dir, "history.csv", dir));
    std::string known;
    for (const auto& c : h.columns) known += (known.empty() ? "" : ", ") + c;
    const auto* x = h.column(o.x);
    if (!x)
      throw std::runtime_error("no column '" + o.x + "' in " + csv.string() + " (columns: " + known + ")");
    if (x->empty()) throw std::runtime_error(csv.string() + " has no rows");
    for (const auto& y : o.y)
      if (!h.column(y))
        throw std::runtime_error("no column '" + y + "' in " + csv.string() + " (columns: " + known + ")");
    // A chart axis over an infinite or NaN value has no range to draw.
    std::vector<std::string> plotted = o.y;
    plotted.push_back(o.x);
    for (const auto& c : plotted) {
      const auto* v = h.column(c);
      const auto bad = std::find_if(v->begin(), v->end(), [](double d) { return !std::isfinite(d); });
      if (bad != v->end())
        throw std::runtime_error(csv.string() + ": column '" + c + "' holds " + std::to_string(*bad) + " in data row " +
                                 std::to_string(bad - v->begin() + 1) + " (expected finite numbers to plot)");
    }
    histories.push_back(std::move(h));
  }

  // Up to two display units: the first on the left axis, the second on the right.
  std::vector<std::string> units;
  for (const auto& y : o.y) {
    const std::string u = column_unit(y).unit;
    if (std::find(units.begin(), units.end(), u) == units.end()) units.push_back(u);
  }
  if (units.size() > 2)
    throw std::runtime_error("the --y columns have " + std::to_string(units.size()) +
                             " different units; a plot shows at most two");

  const std::string out =
      o.out.empty() ? (fs::path(dirs.front()) / ("plot_" + o.y.front() + ".png")).string() : o.out;
  check_out_dir(out, "--out");

  const ColumnUnit xu = column_unit(o.x);
  const int font = std::max(11, o.height / 36);
  ChartWindow cw(o.width, o.height);
  vtkChartXY* chart = cw.chart;

  std::map<std::string, int> count_per_unit;
  for (const auto& y : o.y) ++count_per_unit[column_unit(y).unit];
  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const auto& h : histories) {
    const auto* x = h.column(o.x);
    t0 = std::min(t0, *std::min_element(x->begin(), x->end()));
    t1 = std::max(t1, *std::max_element(x->begin(), x->end()));
  }
  std::vector<std::optional<RodScene>> rods;
  for (const auto& dir : dirs)
    rods.push_back(o.theory == "rod1d" ? std::optional<RodScene>(rod_scene(dir)) : std::nullopt);
  if (o.theory == "rod1d" && o.x != "time_s") throw std::runtime_error("--theory rod1d needs --x time_s");

  std::size_t colour = 0;
  std::array<Extent, 2> extents;
  std::vector<TheoryLine> theory;
  bool mean_skipped = false;
  for (std::size_t r = 0; r < dirs.size(); ++r) {
    const History& h = histories[r];
    const auto* x = h.column(o.x);
    for (const auto& y : o.y) {
      const ColumnUnit yu = column_unit(y);
      const auto rgb = kLineColors[colour++ % kLineColors.size()];
      vtkPlot* p = add_line(chart, several ? labels[r] + ": " + y : y, *x, *h.column(y), xu.scale, yu.scale,
                            rgb, false);
      const int corner = yu.unit == units.front() ? 0 : 1;
      chart->SetPlotCorner(p, corner);
      extents[corner].add(*h.column(y), yu.scale);
      if (!rods[r]) continue;
      const std::string pv = probe_of(y, "vz_mps"), ps = probe_of(y, "stress_zz_Pa"),
                        bm = body_of(y, "mean_vz_mps");
      const TheoryRod* rod = nullptr;
      TheoryKind kind = TheoryKind::mid_velocity;
      if (!pv.empty() || !ps.empty()) {
        rod = rods[r]->rod_for(pv.empty() ? ps : pv);
        kind = pv.empty() ? TheoryKind::mid_stress : TheoryKind::mid_velocity;
      } else if (!bm.empty()) {
        rod = rods[r]->rod_named(bm);
        kind = TheoryKind::mean_velocity;
        if (rod && !rods[r]->separates()) {
          rod = nullptr;
          mean_skipped = true;
        }
      }
      if (!rod) continue;
      TheoryLine line{y, labels[r], corner, {}, {}, xu.scale, yu.scale};
      theory_curve(rod->impact, kind, t0, t1, line.x, line.y);
      extents[corner].add(line.y, yu.scale);
      theory.push_back(std::move(line));
    }
  }
  if (o.theory == "rod1d" && theory.empty()) {
    std::string names;
    for (const auto& [probe, k] : rods.front()->probe_rod) names += (names.empty() ? "" : ", ") + probe;
    if (names.empty())
      for (const auto& rod : rods.front()->rods) names += (names.empty() ? "" : ", ") + rod.name;
    throw std::runtime_error(
        "--theory rod1d applies to columns probe.<name>.vz_mps and probe.<name>.stress_zz_Pa of a "
        "probe on a rod (" +
        names + "), and <rod>.mean_vz_mps of a run with CSPH contact; " +
        (mean_skipped ? "the runs given have contact.method rsph or none (the rods do not separate)"
                      : "none was given with --y"));
  }
  draw_theory(chart, theory, false);

  style_axis(chart->GetAxis(vtkAxis::BOTTOM), axis_title(xu.quantity, xu.unit), font);
  if (t1 > t0) {
    chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::BOTTOM)->SetRange(t0 * xu.scale, t1 * xu.scale);
  }
  for (std::size_t g = 0; g < units.size(); ++g) {
    set_padded_range(chart->GetAxis(g == 0 ? vtkAxis::LEFT : vtkAxis::RIGHT), extents[g]);
    if (g == 0) set_fixed_range(chart->GetAxis(vtkAxis::LEFT), o.yrange);
    std::string quantity = generic_quantity(units[g]);
    if (count_per_unit[units[g]] == 1)
      for (const auto& y : o.y)
        if (column_unit(y).unit == units[g]) quantity = column_unit(y).quantity;
    std::string title = axis_title(quantity, units[g]);
    if (g == 0 && !o.ylabel.empty()) title = o.ylabel;
    style_axis(chart->GetAxis(g == 0 ? vtkAxis::LEFT : vtkAxis::RIGHT), title, font);
  }
  place_legend(chart, o.legend, font);
  set_title(chart, o.title, font);

  cw.window.render_to_file(out);
  std::cout << "csph plot: wrote " << out << '\n';
  return out;
}

std::vector<ProfileCurve> extract_profile(const Snapshot& snap, const std::string& spec, bool near_axis,
                                          bool along_axial) {
  std::optional<ScalarField> f;
  try {
    f = select_field(snap, spec);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  if (!f) {
    std::string known;
    for (const auto& field : snap.fields) known += (known.empty() ? "" : ", ") + field.name;
    throw std::runtime_error("no field '" + base_field_name(spec) + "' in the frame (fields: " + known + ")");
  }
  int n_bodies = 0;
  for (int b : snap.body) n_bodies = std::max(n_bodies, b + 1);
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(n_bodies));
  for (std::size_t i = 0; i < snap.size(); ++i) {
    if (near_axis) {
      const double d = i < snap.spacing.size() ? snap.spacing[i] : 0.0;
      if (!(std::abs(snap.x[i]) < 0.75 * d)) continue;
    }
    members[static_cast<std::size_t>(i < snap.body.size() ? snap.body[i] : 0)].push_back(i);
  }
  const std::vector<double>& coord = along_axial ? snap.y : snap.x;
  std::vector<ProfileCurve> out;
  for (int b = 0; b < n_bodies; ++b) {
    auto& idx = members[static_cast<std::size_t>(b)];
    if (idx.empty()) continue;
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t l, std::size_t r) { return coord[l] < coord[r]; });
    ProfileCurve c;
    c.body = b;
    c.body_name = b < static_cast<int>(snap.body_names.size()) ? snap.body_names[b] : "body" + std::to_string(b);
    for (std::size_t i : idx) {
      c.s.push_back(coord[i]);
      c.value.push_back(f->values[i]);
    }
    out.push_back(std::move(c));
  }
  if (out.empty())
    throw std::runtime_error(near_axis ? "no particle lies within 0.75 spacing of the axis"
                                       : "the frame has no particles");
  return out;
}

namespace {

// The axial velocity or axial stress component, which the rod theory gives along the rod.
enum class ProfileTheory { none, velocity, stress };
ProfileTheory profile_theory_kind(const std::string& spec, Geometry g) {
  const std::string base = base_field_name(spec);
  const std::string comp = spec.size() > base.size() ? spec.substr(base.size() + 1) : "";
  const bool axi = g == Geometry::axisymmetric;
  if (base == "velocity" && (comp == "1" || comp == (axi ? "z" : "y"))) return ProfileTheory::velocity;
  if (base == "stress" && (comp == "1" || comp == (axi ? "zz" : "yy"))) return ProfileTheory::stress;
  return ProfileTheory::none;
}

// The theory along one rod at time t: (z, value) with vertical steps at the fronts.
void rod_profile(const TheoryRod& rod, ProfileTheory kind, double t, std::vector<double>& zs,
                 std::vector<double>& vs) {
  const auto& r = rod.impact;
  const double L = r.length_m, c = r.bar_speed_mps;
  std::vector<double> cuts{0.0, L};
  for (double s : {c * t, 2.0 * L - c * t})
    if (s > 0.0 && s < L) cuts.push_back(s);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  zs.clear();
  vs.clear();
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
    const double v =
        kind == ProfileTheory::velocity ? rod1d::velocity_at(r, mid, t) : rod1d::axial_stress_at(r, mid, t);
    for (double s : {cuts[k], cuts[k + 1]}) {
      zs.push_back(*rod.face_z - r.direction * s);  // the rod lies behind its impact face
      vs.push_back(v);
    }
  }
}

std::string safe_file_part(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) c = '_';
  return s;
}

}  // namespace

std::string plot_profile(const PlotOptions& o) {
  if (!o.profile_at_s) throw std::runtime_error("plot_profile needs a time (--profile-at)");
  if (o.y.empty()) throw std::runtime_error("--profile-at needs at least one --y FIELD (e.g. velocity.z)");
  if (!o.theory.empty() && o.theory != "rod1d")
    throw std::runtime_error("unknown --theory '" + o.theory + "' (known: rod1d)");
  const bool axial = o.along == "z" || o.along == "y";
  if (!axial && o.along != "r" && o.along != "x")
    throw std::runtime_error("--along '" + o.along + "': give z (or y), the axial coordinate, or r (or x)");
  const std::vector<std::string> dirs = effective_dirs(o);
  const std::vector<std::string> labels = run_labels(dirs, o.labels);
  const bool several = dirs.size() > 1 || !o.labels.empty();
  const double t = *o.profile_at_s;

  std::vector<RunInfo> runs;
  for (const auto& d : dirs) runs.push_back(open_run(d));
  const Geometry geometry = run_geometry(runs.front());
  for (const auto& r : runs)
    if (run_geometry(r) != geometry)
      throw std::runtime_error("runs differ in geometry: '" + runs.front().name + "' is " +
                               to_string(geometry) + ", '" + r.name + "' is " + to_string(run_geometry(r)) +
                               "; plot profiles of one geometry only");
  std::vector<Snapshot> snaps;
  for (const auto& r : runs) snaps.push_back(read_frame(r, nearest_frame(r, t)));

  const bool near = o.near_axis.value_or(axial && geometry == Geometry::axisymmetric);
  if (near && !axial)
    throw std::runtime_error("--near-axis keeps the particles on the axis, a line along z: it needs --along z");
  const bool axi = geometry == Geometry::axisymmetric;
  const std::string coord = axial ? (axi ? "z" : "y") : (axi ? "r" : "x");

  // One display unit for all fields.
  std::string si_unit;
  std::vector<std::string> titles;
  for (const auto& y : o.y) {
    std::optional<ScalarField> f;
    try {
      f = select_field(snaps.front(), y);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("run '" + labels.front() + "': " + e.what());
    }
    if (!f) {
      std::string known;
      for (const auto& field : snaps.front().fields) known += (known.empty() ? "" : ", ") + field.name;
      throw std::runtime_error("run '" + labels.front() + "' has no field '" + base_field_name(y) +
                               "' (fields: " + known + ")");
    }
    if (&y != &o.y.front() && display_unit(f->unit).unit != display_unit(si_unit).unit)
      throw std::runtime_error("the --y fields of a profile must share one unit: '" + o.y.front() + "' is in " +
                               display_unit(si_unit).unit + ", '" + y + "' in " + display_unit(f->unit).unit);
    if (&y == &o.y.front()) si_unit = f->unit;
    titles.push_back(f->title);
  }
  const DisplayUnit du = display_unit(si_unit);
  std::ostringstream stem;
  stem << "profile_" << safe_file_part(o.y.front()) << "_" << std::setprecision(4) << t * 1e6 << "us.png";
  const std::string out = o.out.empty() ? (fs::path(dirs.front()) / stem.str()).string() : o.out;
  check_out_dir(out, "--out");
  if (!o.csv.empty()) check_out_dir(o.csv, "--csv");

  const int font = std::max(11, o.height / 36);
  ChartWindow cw(o.width, o.height);
  vtkChartXY* chart = cw.chart;
  Extent xe, ye;
  std::ofstream csv;
  if (!o.csv.empty()) {
    csv.open(o.csv);
    if (!csv) throw std::runtime_error("cannot write " + o.csv);
    csv << coord << "_mm";
    for (const auto& y : o.y) csv << ',' << y;
    csv << ",body" << (several ? ",run" : "") << '\n';
    csv << std::setprecision(10);
  }
  std::vector<TheoryLine> theory;
  std::size_t colour = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    std::vector<std::vector<ProfileCurve>> per_field;
    for (const auto& y : o.y) {
      try {
        per_field.push_back(extract_profile(snaps[r], y, near, axial));
      } catch (const std::runtime_error& e) {
        throw std::runtime_error("run '" + labels[r] + "': " + e.what());
      }
    }
    for (std::size_t k = 0; k < o.y.size(); ++k) {
      std::array<unsigned char, 3> run_rgb = kLineColors[colour % kLineColors.size()];
      if (several) ++colour;
      bool first_body = true;
      for (const auto& c : per_field[k]) {
        // One run: a colour and a legend entry per body. Several: a colour and an entry per run.
        const auto rgb = several ? run_rgb : kLineColors[colour++ % kLineColors.size()];
        std::string label = several ? labels[r] : c.body_name;
        if (o.y.size() > 1) label += ": " + o.y[k];
        vtkPlot* p = add_line(chart, label, c.s, c.value, 1e3, du.scale, rgb, false, !near);
        if (several && !first_body) p->SetLegendVisibility(false);
        first_body = false;
        xe.add(c.s, 1e3);
        ye.add(c.value, du.scale);
      }
    }
    if (csv.is_open())
      for (std::size_t b = 0; b < per_field.front().size(); ++b) {
        const ProfileCurve& c = per_field.front()[b];
        for (std::size_t i = 0; i < c.s.size(); ++i) {
          csv << c.s[i] * 1e3;
          for (const auto& f : per_field) csv << ',' << f[b].value[i];
          csv << ',' << c.body_name << (several ? "," + labels[r] : "") << '\n';
        }
      }
    if (o.theory == "rod1d") {
      if (!axial) throw std::runtime_error("--theory rod1d draws profiles along z only");
      const RodScene scene = rod_scene(dirs[r]);
      for (std::size_t k = 0; k < o.y.size(); ++k) {
        const ProfileTheory kind = profile_theory_kind(o.y[k], geometry);
        if (kind == ProfileTheory::none)
          throw std::runtime_error("--theory rod1d gives the axial velocity (velocity." + coord +
                                   ") and the axial stress (stress." + coord + coord + ") along the rods, not '" +
                                   o.y[k] + "'");
        if (!scene.separates() && snaps[r].time_s > rod1d::contact_time(scene.rods.front().impact)) continue;
        for (const auto& rod : scene.rods) {
          if (!rod.face_z)
            throw std::runtime_error("--theory rod1d: bodies in " + dirs[r] +
                                     "/scene.json need shape.center to place the rods");
          TheoryLine line{o.y[k], labels[r], 0, {}, {}, 1e3, du.scale};
          rod_profile(rod, kind, snaps[r].time_s, line.x, line.y);
          ye.add(line.y, du.scale);
          theory.push_back(std::move(line));
        }
      }
    }
  }
  if (o.theory == "rod1d" && theory.empty())
    throw std::runtime_error(
        "--theory rod1d: the rods of these runs do not separate (contact.method rsph or none) and the "
        "time is past the contact, where the 1D theory of separating rods does not apply");
  draw_theory(chart, theory, true);

  const std::string ctitle = std::string(axi && axial ? "axial position " : "") + coord;
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), axis_title(ctitle, "mm"), font);
  if (xe.hi > xe.lo) {
    // Lines end at the frame; points (every particle) keep clear of it.
    const double pad = near ? 0.0 : 0.03 * (xe.hi - xe.lo);
    chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::BOTTOM)->SetRange(xe.lo - pad, xe.hi + pad);
  }
  set_padded_range(chart->GetAxis(vtkAxis::LEFT), ye);
  set_fixed_range(chart->GetAxis(vtkAxis::LEFT), o.yrange);
  std::string ytitle = o.y.size() == 1 ? titles.front() : axis_title(base_field_name(o.y.front()), du.unit);
  if (!o.ylabel.empty()) ytitle = o.ylabel;
  style_axis(chart->GetAxis(vtkAxis::LEFT), ytitle, font);
  place_legend(chart, o.legend, font);

  std::string title = o.title;
  if (title.empty()) {
    title = "t = ";
    for (std::size_t r = 0; r < snaps.size(); ++r) {
      const bool same = r > 0 && std::abs(snaps[r].time_s - snaps[0].time_s) < 1e-12;
      if (r > 0 && same) continue;
      title += (r > 0 ? ", " : "") + format_time_us(snaps[r].time_s) +
               (snaps.size() > 1 && !std::all_of(snaps.begin(), snaps.end(),
                                                 [&](const Snapshot& s) {
                                                   return std::abs(s.time_s - snaps[0].time_s) < 1e-12;
                                                 })
                    ? " (" + labels[r] + ")"
                    : "");
    }
    if (near) title += ", particles on the axis";
  }
  set_title(chart, title, font);

  cw.window.render_to_file(out);
  if (csv.is_open()) {
    csv.close();
    if (!csv) throw std::runtime_error("cannot write " + o.csv);
    std::cout << "csph plot: wrote " << o.csv << '\n';
  }
  std::cout << "csph plot: wrote " << out << '\n';
  return out;
}

void plot_study(const StudyPlot& plot, const std::string& png_path) {
  check_out_dir(png_path, "study.png");
  constexpr double kFloor = 1e-5;  // |error| drawn no lower than this (log axis)
  auto floored = [kFloor](std::vector<double> e) {
    for (double& x : e) x = std::max(x, kFloor);
    return e;
  };
  const int font = std::max(11, plot.height / 36);
  ChartWindow cw(plot.width, plot.height);
  vtkChartXY* chart = cw.chart;
  Extent ex, ey;
  std::size_t colour = 0;
  for (const auto& s : plot.checks) {
    if (s.wall_s.empty()) continue;
    vtkPlot* points = add_line(chart, s.name, s.wall_s, floored(s.error), 1.0, 100.0,
                               kLineColors[colour++ % kLineColors.size()], false, true);
    if (auto* pp = vtkPlotPoints::SafeDownCast(points)) pp->SetMarkerSize(10.0f);
    ex.add(s.wall_s, 1.0);
    ey.add(floored(s.error), 100.0);
  }
  if (!plot.front.wall_s.empty()) {
    std::vector<std::size_t> order(plot.front.wall_s.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return plot.front.wall_s[a] < plot.front.wall_s[b]; });
    std::vector<double> fx, fy;
    for (std::size_t i : order) {
      fx.push_back(plot.front.wall_s[i]);
      fy.push_back(std::max(plot.front.error[i], kFloor));
    }
    // One point is no line: drawn as a marker.
    add_line(chart, plot.front.name, fx, fy, 1.0, 100.0, kTheoryColor, true, fx.size() < 2);
    ex.add(fx, 1.0);
    ey.add(fy, 100.0);
  }
  if (!(ex.hi >= ex.lo)) throw std::runtime_error("study plot: no run has a check value to draw");
  // Log axes over whole decades around the data.
  for (auto [axis, e] : {std::pair{chart->GetAxis(vtkAxis::BOTTOM), ex}, std::pair{chart->GetAxis(vtkAxis::LEFT), ey}}) {
    axis->SetLogScale(true);
    axis->SetBehavior(vtkAxis::FIXED);
    axis->SetUnscaledRange(std::pow(10.0, std::floor(std::log10(e.lo))), std::pow(10.0, std::ceil(std::log10(e.hi))));
  }
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), "wall time [s]", font);
  style_axis(chart->GetAxis(vtkAxis::LEFT), "|relative error| [%]", font);
  place_legend(chart, "top-right", font);
  cw.window.render_to_file(png_path);
}


// ---- study mode ------------------------------------------------------------------------------

namespace {

// The column behind --x in a study table, and the component asked for with "key[k]".
struct StudyKey {
  std::string column;
  std::optional<std::size_t> component;
};

// Column names of a study table, for messages.
std::string study_columns(const csph::TextCsv& t) {
  std::string known;
  for (const auto& c : t.columns) known += (known.empty() ? "" : ", ") + c;
  return known;
}

StudyKey study_key(const std::string& x, const csph::TextCsv& t, const std::string& csv) {
  if (t.column(x) >= 0) return {x, std::nullopt};
  const auto open = x.rfind('[');
  if (open != std::string::npos && open > 0 && x.back() == ']') {
    const std::string digits = x.substr(open + 1, x.size() - open - 2);
    if (!digits.empty() && digits.size() < 6 && std::all_of(digits.begin(), digits.end(), [](char c) {
          return c >= '0' && c <= '9';
        }) && t.column(x.substr(0, open)) >= 0)
      return {x.substr(0, open), std::stoul(digits)};
  }
  throw std::runtime_error("--x " + x + ": no such column or varied key in " + csv +
                           " (expected a --vary key, KEY[k] for component k of its array values, or a numeric "
                           "column; columns: " + study_columns(t) + ")");
}

// A study.csv cell as a number: a number, or an array of numbers (a varied vector, written as
// JSON) as its Euclidean norm or one component. nullopt for an empty cell; throws (with `what`
// in front) for text that is neither.
std::optional<double> study_number(const std::string& cell, const std::optional<std::size_t>& component,
                                   const std::string& what) {
  if (cell.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() + cell.size()) {
    if (component)
      throw std::runtime_error(what + ": the value " + cell + " is a number, not an array (drop the [" +
                               std::to_string(*component) + "])");
    return v;
  }
  const nlohmann::json j = nlohmann::json::parse(cell, nullptr, false);
  const bool numbers = j.is_array() && !j.empty() &&
                       std::all_of(j.begin(), j.end(), [](const nlohmann::json& e) { return e.is_number(); });
  if (!numbers)
    throw std::runtime_error(what + ": '" + cell.substr(0, 60) +
                             "' is not a number or an array of numbers (expected a numeric column)");
  if (component) {
    if (*component >= j.size())
      throw std::runtime_error(what + ": the value " + cell + " has no component " + std::to_string(*component) +
                               " (it has " + std::to_string(j.size()) + ", from 0)");
    return j[*component].get<double>();
  }
  double sum = 0.0;
  for (const auto& e : j) sum += e.get<double>() * e.get<double>();
  return std::sqrt(sum);
}

// How a study column or key is drawn: its name without ".value", the unit from a suffix as in
// history mode; wall_s and cpu_s stay in seconds, and a scene key ending in "velocity" (the
// bodies' initial velocities) is in m/s.
ColumnUnit study_unit(const std::string& name) {
  std::string base = name;
  const std::string value = ".value";
  if (base.size() > value.size() && base.compare(base.size() - value.size(), value.size(), value) == 0)
    base.resize(base.size() - value.size());
  if (base == "wall_s" || base == "cpu_s") return {base == "wall_s" ? "wall time" : "CPU time", "s", 1.0};
  ColumnUnit u = column_unit(base);
  const std::string velocity = "velocity";
  if (u.unit.empty() && base.size() >= velocity.size() &&
      base.compare(base.size() - velocity.size(), velocity.size(), velocity) == 0)
    u.unit = "m/s";
  return u;
}

std::string format_number(double v) {
  std::ostringstream o;
  o << std::setprecision(6) << v;
  return o.str();
}

// The measured points of --measured: two numeric columns under a header.
void read_measured(const std::string& path, std::vector<double>& x, std::vector<double>& y) {
  if (!fs::is_regular_file(path))
    throw std::runtime_error("--measured " + path + ": no such file (expected a CSV: a header, then impact "
                             "speed,residual speed rows)");
  const History t = read_history_csv(path);
  if (t.columns.size() != 2)
    throw std::runtime_error("--measured " + path + ": " + std::to_string(t.columns.size()) +
                             " columns (expected two: impact speed, residual speed, under a header)");
  if (t.values[0].empty()) throw std::runtime_error("--measured " + path + " has no rows (expected points under its header)");
  for (std::size_t i = 0; i < t.values[0].size(); ++i)
    if (!std::isfinite(t.values[0][i]) || !std::isfinite(t.values[1][i]))
      throw std::runtime_error("--measured " + path + ": data row " + std::to_string(i + 1) +
                               " is not finite (expected numbers)");
  x = t.values[0];
  y = t.values[1];
}

}  // namespace

StudyFigure plot_study_column(const PlotOptions& o) {
  if (o.study.empty()) throw std::runtime_error("plot_study_column needs a study directory (--study)");
  if (o.y.size() != 1)
    throw std::runtime_error("--study plots one --y COLUMN against --x KEY (" + std::to_string(o.y.size()) +
                             " were given)");
  if (o.x.empty()) throw std::runtime_error("--study needs --x KEY, a varied key or a column of study.csv");
  if (!o.theory.empty()) throw std::runtime_error("--theory applies to history plots, not to --study");
  if (!o.fit.empty() && o.fit != "recht_ipson")
    throw std::runtime_error("unknown --fit '" + o.fit + "' (known: recht_ipson)");
  if (o.fit.empty() && (o.fit_p || o.fit_a || !o.csv.empty() || o.keep_unhealthy))
    throw std::runtime_error(std::string(o.fit_p ? "--fit-p" : o.fit_a ? "--fit-a" : !o.csv.empty() ? "--csv" : "--keep-unhealthy") +
                             " with --study applies to a fit: give --fit recht_ipson with it");
  const std::string csv_path = (fs::path(o.study) / "study.csv").string();
  if (!fs::exists(csv_path))
    throw std::runtime_error("--study " + o.study + ": no " + csv_path +
                             " (expected the table `csph study --out " + o.study + "` writes)");
  const csph::TextCsv t = csph::read_text_csv(csph::path_in_run_dir(o.study, "study.csv", o.study));
  const StudyKey key = study_key(o.x, t, csv_path);
  const std::string& ycol = o.y.front();
  if (t.column(ycol) < 0)
    throw std::runtime_error("--y " + ycol + ": no such column in " + csv_path + " (columns: " + study_columns(t) + ")");
  const long xi = t.column(key.column), yi = t.column(ycol), si = t.column("status"), ri = t.column("run");
  // The run-health verdict of each row (run/study_health.h). A study.csv written before csph
  // study had the column has none: its runs are taken as they are, as before.
  const long hi = t.column("health");

  // The points: completed runs with finite x and y.
  StudyFigure fig;
  std::vector<double> xs, ys;
  std::vector<std::string> unhealthy;  // plotted runs whose health is "fail: …", for the fit
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const std::string run = ri >= 0 ? row[ri] : "row " + std::to_string(r + 1);
    const std::string where = csv_path + ":" + std::to_string(t.lines[r]);
    if (si >= 0 && row[si] != "completed") {
      fig.left_out.push_back(run + " (status " + row[si] + ")");
      continue;
    }
    const auto x = study_number(row[xi], key.component, where + ": --x " + o.x);
    const auto y = study_number(row[yi], std::nullopt, where + ": --y " + ycol);
    if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) {
      fig.left_out.push_back(run + " (no finite value of " + (!x || !std::isfinite(*x) ? o.x : ycol) + ")");
      continue;
    }
    xs.push_back(*x);
    ys.push_back(o.negate_y ? -*y : *y);
    fig.plotted.push_back(run);
    if (hi >= 0 && row[hi].rfind("fail", 0) == 0) {
      const ColumnUnit u = study_unit(key.column);
      std::ostringstream what;
      what << run << " (row " << r + 1 << ", impact speed " << std::setprecision(6) << *x * u.scale
           << (u.unit.empty() ? "" : " " + u.unit) << "): " << row[hi];
      unhealthy.push_back(what.str());
    }
  }
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
    return s;
  };
  if (xs.empty())
    throw std::runtime_error(csv_path + ": no completed run has a number in both " + o.x + " and " + ycol + " (" +
                             std::to_string(t.rows.size()) + " rows" +
                             (fig.left_out.empty() ? "" : "; left out: " + joined(fig.left_out)) + ")");
  if (!fig.left_out.empty())
    std::cerr << "csph plot: left out " << fig.left_out.size() << " of " << t.rows.size() << " runs of " << csv_path
              << ": " << joined(fig.left_out) << '\n';
  std::vector<double> mx, my;
  if (!o.measured.empty()) read_measured(o.measured, mx, my);

  const std::string out = o.out.empty() ? (fs::path(o.study) / ("plot_" + safe_file_part(ycol) + ".png")).string() : o.out;
  check_out_dir(out, "--out");
  if (!o.csv.empty()) check_out_dir(o.csv, "--csv");

  // The fit, before any drawing: a refused fit writes nothing.
  const ColumnUnit xu = study_unit(key.column);
  ColumnUnit yu = study_unit(ycol);
  if (o.negate_y) yu.quantity = "-" + yu.quantity;
  const std::string x_unit = xu.unit.empty() ? "" : " " + xu.unit, y_unit = yu.unit.empty() ? "" : " " + yu.unit;
  std::optional<csph::BallisticLimit> estimate;
  if (o.fit == "recht_ipson" && !unhealthy.empty()) {
    std::string list;
    for (const auto& u : unhealthy) list += "\n  " + u;
    const std::string head = std::to_string(unhealthy.size()) + " of the " + std::to_string(xs.size()) +
                             " runs fitted failed the run-health check (" + csv_path + ", column health):" + list;
    if (!o.keep_unhealthy)
      throw std::runtime_error("--fit recht_ipson of " + ycol + " against " + o.x + ": " + head +
                               "\nA fit through them would carry their errors; give --keep-unhealthy to fit anyway");
    std::cerr << "csph plot: warning: fitting with --keep-unhealthy: " << head << '\n';
  }
  if (o.fit == "recht_ipson") {
    std::vector<csph::BallisticPoint> pts;
    for (std::size_t i = 0; i < xs.size(); ++i) pts.push_back({xs[i], ys[i]});
    csph::RechtIpsonOptions fo;
    fo.p = o.fit_p;
    fo.a = o.fit_a;
    try {
      fig.fit = csph::fit_recht_ipson(pts, fo);
      estimate = csph::ballistic_limit_estimate(pts);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("--fit recht_ipson of " + ycol + " against " + o.x + " in " + csv_path + ": " + e.what());
    }
  }

  const int font = std::max(11, o.height / 36);
  ChartWindow cw(o.width, o.height);
  vtkChartXY* chart = cw.chart;
  Extent xe, ye;
  const auto marker = [&](vtkPlot* p, int style) {
    if (auto* pp = vtkPlotPoints::SafeDownCast(p)) {
      pp->SetMarkerStyle(style);
      pp->SetMarkerSize(10.0f);
    }
  };
  const std::string sim_label = o.labels.empty() ? "simulated" : o.labels.front();
  marker(add_line(chart, sim_label, xs, ys, xu.scale, yu.scale, kLineColors[0], false, true), vtkPlotPoints::CIRCLE);
  xe.add(xs, xu.scale);
  ye.add(ys, yu.scale);
  if (!mx.empty()) {
    marker(add_line(chart, o.measured_label, mx, my, xu.scale, yu.scale, kLineColors[1], false, true),
           vtkPlotPoints::SQUARE);
    xe.add(mx, xu.scale);
    ye.add(my, yu.scale);
  }
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  if (fig.fit) xe.add({fig.fit->ballistic_limit}, xu.scale);
  set_padded_range(bottom, xe);
  if (fig.fit) {
    // The curve over the axis (speeds ≥ 0): 0 up to v_bl, then points crowded towards v_bl,
    // where it rises steeply.
    const auto& f = *fig.fit;
    const double lo = std::max(0.0, bottom->GetMinimum() / xu.scale), hi = bottom->GetMaximum() / xu.scale;
    std::vector<double> cx, cy;
    if (lo < f.ballistic_limit) cx = {lo};
    for (int k = 0; k <= 200 && hi > f.ballistic_limit; ++k) {
      const double s = k / 200.0;
      cx.push_back(std::max(lo, f.ballistic_limit) + (hi - std::max(lo, f.ballistic_limit)) * s * s);
    }
    for (double v : cx) cy.push_back(csph::recht_ipson(v, f.a, f.p, f.ballistic_limit));
    add_line(chart, "Recht-Ipson fit: a = " + format_number(f.a) + ", p = " + format_number(f.p), cx, cy, xu.scale,
             yu.scale, kTheoryColor, true);
    ye.add(cy, yu.scale);
  }
  set_padded_range(left, ye);
  set_fixed_range(left, o.yrange);
  if (fig.fit) {
    const double v = fig.fit->ballistic_limit, y0 = left->GetMinimum() / yu.scale, y1 = left->GetMaximum() / yu.scale;
    vtkPlot* line = add_line(chart, "v_bl = " + format_number(v * xu.scale) + x_unit, {v, v}, {y0, y1}, xu.scale,
                             yu.scale, kLineColors[2], true);
    line->GetPen()->SetLineType(vtkPen::DASH_DOT_LINE);
  }
  const bool arrays = std::any_of(t.rows.begin(), t.rows.end(), [&](const auto& row) { return row[xi].rfind('[', 0) == 0; });
  const std::string xq = key.component ? xu.quantity + "[" + std::to_string(*key.component) + "]"
                         : arrays      ? "|" + xu.quantity + "|"
                                       : xu.quantity;
  style_axis(bottom, axis_title(xq, xu.unit), font);
  style_axis(left, o.ylabel.empty() ? axis_title(yu.quantity, yu.unit) : o.ylabel, font);
  place_legend(chart, o.legend, font);
  set_title(chart, o.title, font);
  cw.window.render_to_file(out);

  if (fig.fit) {
    const auto& f = *fig.fit;
    std::cout << "csph plot: Recht-Ipson fit v_r = a (v_i^p - v_bl^p)^(1/p) of " << (o.negate_y ? "-" : "") << ycol << " against " << xq
              << " (" << f.points << " runs, " << f.bracket.perforated << " perforated): a = " << format_number(f.a)
              << (f.a_free ? "" : " (fixed)") << ", p = " << format_number(f.p) << (f.p_free ? "" : " (fixed)")
              << ", v_bl = " << format_number(f.ballistic_limit * xu.scale) << x_unit
              << ", rms = " << format_number(f.rms * yu.scale) << y_unit << '\n';
    std::cout << "csph plot: ballistic limit without a fit: "
              << (estimate->ok ? format_number(estimate->ballistic_limit * xu.scale) + " +- " +
                                     format_number(estimate->half_width * xu.scale) + x_unit +
                                     " (between the highest stop and the lowest perforation)"
                               : estimate->message)
              << '\n';
    if (!o.csv.empty()) {
      std::ofstream csv(o.csv);
      csv << "a,p,v_bl,rms,runs,perforated,search_lo,search_hi,a_free,p_free,midpoint,half_width\n"
          << std::setprecision(10) << f.a << ',' << f.p << ',' << f.ballistic_limit << ',' << f.rms << ',' << f.points
          << ',' << f.bracket.perforated << ',' << f.search_lo << ',' << f.search_hi << ',' << int(f.a_free) << ','
          << int(f.p_free) << ',';
      if (estimate->ok) csv << estimate->ballistic_limit << ',' << estimate->half_width;
      else csv << ',';
      csv << '\n';
      csv.close();
      if (!csv) throw std::runtime_error("cannot write " + o.csv);
      std::cout << "csph plot: wrote " << o.csv << '\n';
    }
  }
  std::cout << "csph plot: wrote " << out << '\n';
  fig.out = out;
  return fig;
}

}  // namespace csph::render
