// plot: `csph plot` — history.csv columns as a line chart drawn off-screen with VTK's charts,
// optionally with the 1D elastic-wave theory of the symmetric rod impact (rod_theory.h).
#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

const std::vector<double>* History::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == name) return &values[c];
  return nullptr;
}

History read_history_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  History h;
  std::string line;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) {
      const auto b = cell.find_first_not_of(" \t"), e = cell.find_last_not_of(" \t");
      cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
    }
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (h.columns.empty()) {
      h.columns = cells;
      h.values.assign(cells.size(), {});
      continue;
    }
    if (cells.size() != h.columns.size())
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                               " values for " + std::to_string(h.columns.size()) + " columns");
    for (std::size_t c = 0; c < cells.size(); ++c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0')
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": '" + cells[c] + "' in column " +
                                 h.columns[c] + " is not a number");
      h.values[c].push_back(v);
    }
  }
  if (h.columns.empty()) throw std::runtime_error(path + " is empty (expected a header row of column names)");
  return h;
}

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
};

// The two rods of a symmetric impact and which rod each probe samples.
struct RodScene {
  std::vector<TheoryRod> rods;
  std::map<std::string, std::size_t> probe_rod;  // probe name → index in rods

  // The rod behind history columns "probe.<name>.…": the probe's body, else a body so named.
  const TheoryRod* rod_for(const std::string& probe) const {
    if (const auto it = probe_rod.find(probe); it != probe_rod.end()) return &rods[it->second];
    for (const auto& r : rods)
      if (r.name == probe) return &r;
    return nullptr;
  }
};

// Reads the two-rod symmetric impact from DIR/scene.json (see `csph plot --help`).
RodScene rod_scene(const std::string& dir) {
  const fs::path path = fs::path(dir) / "scene.json";
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("--theory rod1d reads the rods from " + path.string() +
                             ", which cannot be opened");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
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
  RodScene scene{rods, {}};
  if (j.contains("probes") && j["probes"].is_array())
    for (const auto& p : j["probes"]) {
      if (!p.contains("name") || !p["name"].is_string() || !p.contains("body")) continue;
      const auto& b = p["body"];
      for (std::size_t k = 0; k < rods.size(); ++k)
        if ((b.is_string() && b.get<std::string>() == rods[k].name) ||
            (b.is_number_integer() && b.get<long>() == long(k)))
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

// Theory curve over [t0, t1] with vertical steps at the wave arrivals.
void theory_curve(const rod1d::RodImpact& r, bool stress, double t0, double t1, std::vector<double>& ts,
                  std::vector<double>& vs) {
  const auto f = [&](double t) { return stress ? rod1d::mid_axial_stress(r, t) : rod1d::mid_velocity(r, t); };
  ts = {t0};
  vs = {f(t0)};
  for (double b : {rod1d::arrival_time(r), rod1d::release_time(r)})
    if (b > t0 && b < t1) {
      ts.push_back(b);
      vs.push_back(vs.back());
      ts.push_back(b);
      vs.push_back(f(b));
    }
  ts.push_back(t1);
  vs.push_back(f(t1));
}

vtkPlot* add_line(vtkChartXY* chart, const std::string& name, const std::vector<double>& x,
                  const std::vector<double>& y, double xs, double ys, const std::array<unsigned char, 3>& rgb,
                  bool dashed) {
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
  vtkPlot* line = chart->AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, 1);
  line->SetColor(rgb[0], rgb[1], rgb[2], 255);
  line->SetWidth(dashed ? 1.5f : 2.5f);
  line->SetLabel(name);
  if (dashed) line->GetPen()->SetLineType(vtkPen::DASH_LINE);
  return line;
}

// Data extent of the lines on one vertical axis.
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

void style_axis(vtkAxis* axis, const std::string& title, int font) {
  axis->SetTitle(title);
  style_text(axis->GetTitleProperties(), font);
  style_text(axis->GetLabelProperties(), static_cast<int>(0.85 * font));
}

}  // namespace

std::string plot_history(const PlotOptions& o) {
  if (o.y.empty()) throw std::runtime_error("plot needs at least one --y COLUMN");
  if (!o.theory.empty() && o.theory != "rod1d")
    throw std::runtime_error("unknown --theory '" + o.theory + "' (known: rod1d)");
  const fs::path csv = fs::path(o.dir) / "history.csv";
  const History h = read_history_csv(csv.string());
  std::string known;
  for (const auto& c : h.columns) known += (known.empty() ? "" : ", ") + c;
  const auto* x = h.column(o.x);
  if (!x)
    throw std::runtime_error("no column '" + o.x + "' in " + csv.string() + " (columns: " + known + ")");
  if (x->empty()) throw std::runtime_error(csv.string() + " has no rows");
  for (const auto& y : o.y)
    if (!h.column(y))
      throw std::runtime_error("no column '" + y + "' in " + csv.string() + " (columns: " + known + ")");

  // Up to two display units: the first on the left axis, the second on the right.
  std::vector<std::string> units;
  for (const auto& y : o.y) {
    const std::string u = column_unit(y).unit;
    if (std::find(units.begin(), units.end(), u) == units.end()) units.push_back(u);
  }
  if (units.size() > 2)
    throw std::runtime_error("the --y columns have " + std::to_string(units.size()) +
                             " different units; a plot shows at most two");

  const ColumnUnit xu = column_unit(o.x);
  const int font = std::max(11, o.height / 36);
  OffscreenWindow window(o.width, o.height);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  window.vtk_window()->AddRenderer(ren);
  vtkNew<vtkChartXY> chart;
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->AddItem(chart);
  actor->GetScene()->SetRenderer(ren);
  ren->AddActor(actor);

  std::size_t colour = 0;
  std::map<std::string, int> count_per_unit;
  for (const auto& y : o.y) ++count_per_unit[column_unit(y).unit];
  const double t0 = *std::min_element(x->begin(), x->end()), t1 = *std::max_element(x->begin(), x->end());
  const std::optional<RodScene> rods =
      o.theory == "rod1d" ? std::optional<RodScene>(rod_scene(o.dir)) : std::nullopt;
  if (rods && o.x != "time_s") throw std::runtime_error("--theory rod1d needs --x time_s");
  bool theory_drawn = false;
  std::array<Extent, 2> extents;
  for (const auto& y : o.y) {
    const ColumnUnit yu = column_unit(y);
    const auto rgb = kLineColors[colour++ % kLineColors.size()];
    vtkPlot* p = add_line(chart, y, *x, *h.column(y), xu.scale, yu.scale, rgb, false);
    const int corner = yu.unit == units.front() ? 0 : 1;
    chart->SetPlotCorner(p, corner);
    extents[corner].add(*h.column(y), yu.scale);
    if (rods) {
      const std::string pv = probe_of(y, "vz_mps"), ps = probe_of(y, "stress_zz_Pa");
      if (const TheoryRod* rod = rods->rod_for(pv.empty() ? ps : pv); rod && !(pv.empty() && ps.empty())) {
        std::vector<double> ts, vs;
        theory_curve(rod->impact, !ps.empty(), t0, t1, ts, vs);
        vtkPlot* t = add_line(chart, y + " (1D theory)", ts, vs, xu.scale, yu.scale, kTheoryColor, true);
        chart->SetPlotCorner(t, corner);
        extents[corner].add(vs, yu.scale);
        theory_drawn = true;
      }
    }
  }
  if (rods && !theory_drawn) {
    std::string probes;
    for (const auto& [probe, k] : rods->probe_rod) probes += (probes.empty() ? "" : ", ") + probe;
    if (probes.empty())
      for (const auto& rod : rods->rods) probes += (probes.empty() ? "" : ", ") + rod.name;
    throw std::runtime_error(
        "--theory rod1d applies to columns probe.<name>.vz_mps and probe.<name>.stress_zz_Pa of a "
        "probe on a rod (" +
        probes + "); none was given with --y");
  }

  style_axis(chart->GetAxis(vtkAxis::BOTTOM), axis_title(xu.quantity, xu.unit), font);
  if (t1 > t0) {
    chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);
    chart->GetAxis(vtkAxis::BOTTOM)->SetRange(t0 * xu.scale, t1 * xu.scale);
  }
  for (std::size_t g = 0; g < units.size(); ++g) {
    set_padded_range(chart->GetAxis(g == 0 ? vtkAxis::LEFT : vtkAxis::RIGHT), extents[g]);
    std::string quantity = generic_quantity(units[g]);
    if (count_per_unit[units[g]] == 1)
      for (const auto& y : o.y)
        if (column_unit(y).unit == units[g]) quantity = column_unit(y).quantity;
    style_axis(chart->GetAxis(g == 0 ? vtkAxis::LEFT : vtkAxis::RIGHT), axis_title(quantity, units[g]), font);
  }
  chart->SetShowLegend(true);
  style_text(chart->GetLegend()->GetLabelProperties(), static_cast<int>(0.8 * font));

  const std::string out =
      o.out.empty() ? (fs::path(o.dir) / ("plot_" + o.y.front() + ".png")).string() : o.out;
  window.render_to_png(out);
  std::cout << "csph plot: wrote " << out << '\n';
  return out;
}

}  // namespace csph::render
