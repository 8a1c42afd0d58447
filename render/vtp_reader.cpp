// vtp_reader: ParaView collection parsing, scene.json metadata and vtkXMLPolyDataReader input.
#include "render/vtp_reader.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace csph::render {

namespace fs = std::filesystem;

std::string unit_of(const std::string& field_name) {
  static const std::map<std::string, std::string> units{
      {"pressure", "Pa"},          {"stress", "Pa"},          {"velocity", "m/s"}, {"density", "kg/m^3"},
      {"internal_energy", "J/kg"}, {"smoothing_length", "m"}, {"spacing", "m"},    {"plastic_strain", "1"},
      {"contact_force", "N"},      {"penetration", "m"}};
  const auto it = units.find(field_name);
  return it == units.end() ? "" : it->second;
}

std::optional<Geometry> parse_geometry(const std::string& text) {
  if (text == "axisymmetric") return Geometry::axisymmetric;
  if (text == "plane_strain") return Geometry::plane_strain;
  return std::nullopt;
}

namespace {

// The attributes name="value" of one XML start tag's text (after the element name).
std::map<std::string, std::string> xml_attributes(const std::string& tag) {
  std::map<std::string, std::string> out;
  std::size_t i = 0;
  const auto is_name = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  };
  while (i < tag.size()) {
    while (i < tag.size() && !is_name(tag[i])) ++i;
    const std::size_t start = i;
    while (i < tag.size() && is_name(tag[i])) ++i;
    const std::string name = tag.substr(start, i - start);
    while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
    if (name.empty() || i >= tag.size() || tag[i] != '=') continue;
    ++i;
    while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\'')) continue;
    const char quote = tag[i++];
    const std::size_t end = tag.find(quote, i);
    if (end == std::string::npos) throw std::runtime_error("unterminated attribute in <DataSet" + tag + ">");
    out[name] = tag.substr(i, end - i);
    i = end + 1;
  }
  return out;
}

}  // namespace

std::vector<PvdEntry> parse_pvd(const std::string& xml_text) {
  if (xml_text.find("Collection") == std::string::npos)
    throw std::runtime_error("not a ParaView collection (no <Collection> element)");
  std::vector<PvdEntry> entries;
  for (std::size_t at = xml_text.find("<DataSet"); at != std::string::npos;
       at = xml_text.find("<DataSet", at)) {
    const std::size_t close = xml_text.find('>', at);
    if (close == std::string::npos) throw std::runtime_error("unterminated <DataSet> element");
    const std::string tag = xml_text.substr(at + 8, close - at - 8);
    at = close;
    auto a = xml_attributes(tag);
    if (a.count("part") && a["part"] != "0") continue;
    if (!a.count("file") || a["file"].empty())
      throw std::runtime_error("<DataSet> without a file attribute: <DataSet" + tag + ">");
    PvdEntry e;
    e.file = a["file"];
    try {
      std::size_t used = 0;
      e.time_s = a.count("timestep") ? std::stod(a["timestep"], &used) : 0.0;
      if (a.count("timestep") && used != a["timestep"].size()) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw std::runtime_error("<DataSet> with a bad timestep: <DataSet" + tag + ">");
    }
    entries.push_back(e);
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const PvdEntry& l, const PvdEntry& r) { return l.time_s < r.time_s; });
  return entries;
}

std::vector<PvdEntry> read_pvd(const std::string& pvd_path) {
  std::ifstream in(pvd_path);
  if (!in) throw std::runtime_error("cannot open " + pvd_path);
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse_pvd(text.str());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(pvd_path + ": " + e.what());
  }
}

RunInfo open_run(const std::string& dir) {
  RunInfo run;
  run.dir = dir;
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + " is not a directory");
  fs::path p = fs::weakly_canonical(fs::path(dir));
  run.name = p.filename().string();
  const fs::path pvd = fs::path(dir) / "frames.pvd";
  if (!fs::exists(pvd))
    throw std::runtime_error("no frames.pvd in " + dir + " (is it a csph output directory?)");
  run.frames = read_pvd(pvd.string());
  if (run.frames.empty()) throw std::runtime_error(pvd.string() + " lists no frames");

  const fs::path scene = fs::path(dir) / "scene.json";
  if (fs::exists(scene)) {
    std::ifstream in(scene);
    nlohmann::json j;
    try {
      in >> j;
    } catch (const std::exception& e) {
      throw std::runtime_error(scene.string() + ": " + e.what());
    }
    if (j.contains("name") && j["name"].is_string() && !j["name"].get<std::string>().empty())
      run.name = j["name"].get<std::string>();
    if (j.contains("geometry") && j["geometry"].is_string()) {
      run.geometry = parse_geometry(j["geometry"].get<std::string>());
      if (!run.geometry)
        throw std::runtime_error(scene.string() + ": unknown geometry '" + j["geometry"].get<std::string>() +
                                 "'");
    }
    if (j.contains("bodies") && j["bodies"].is_array())
      for (const auto& b : j["bodies"])
        run.body_names.push_back(b.contains("name") && b["name"].is_string()
                                     ? b["name"].get<std::string>()
                                     : "body" + std::to_string(run.body_names.size()));
  }
  return run;
}

namespace {

// Collects VTK error messages from a reader instead of letting them go to stderr.
void collect_error(vtkObject*, unsigned long, void* client, void* call_data) {
  auto* out = static_cast<std::string*>(client);
  if (call_data) *out += static_cast<const char*>(call_data);
}

std::string field_data_string(vtkFieldData* fd, const char* name) {
  if (!fd) return "";
  auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfValues() > 0 ? a->GetValue(0) : "";
}

}  // namespace

Snapshot read_vtp(const std::string& path, const RunInfo* run) {
  if (!fs::exists(path)) throw std::runtime_error("no such file: " + path);
  vtkNew<vtkXMLPolyDataReader> reader;
  std::string errors;
  vtkNew<vtkCallbackCommand> on_error;
  on_error->SetCallback(&collect_error);
  on_error->SetClientData(&errors);
  reader->AddObserver(vtkCommand::ErrorEvent, on_error);
  reader->AddObserver(vtkCommand::WarningEvent, on_error);
  if (!reader->CanReadFile(path.c_str())) throw std::runtime_error(path + " is not a VTK XML PolyData file");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  if (!errors.empty() || !poly) throw std::runtime_error("cannot read " + path + ": " + errors);

  Snapshot s;
  const std::string geometry = field_data_string(poly->GetFieldData(), "geometry");
  if (!geometry.empty()) {
    const auto g = parse_geometry(geometry);
    if (!g) throw std::runtime_error(path + ": unknown geometry '" + geometry + "' in field data");
    s.geometry = *g;
  } else if (run && run->geometry) {
    s.geometry = *run->geometry;
  } else {
    throw std::runtime_error(path + ": geometry unknown (no 'geometry' field data and no scene.json)");
  }
  for (const char* name : {"TimeValue", "time"})
    if (vtkDataArray* t = poly->GetFieldData() ? poly->GetFieldData()->GetArray(name) : nullptr)
      if (t->GetNumberOfTuples() > 0) s.time_s = t->GetComponent(0, 0);
  if (vtkDataArray* st = poly->GetFieldData() ? poly->GetFieldData()->GetArray("step") : nullptr)
    if (st->GetNumberOfTuples() > 0) s.step = static_cast<long>(st->GetComponent(0, 0));

  const vtkIdType n = poly->GetNumberOfPoints();
  s.x.resize(n);
  s.y.resize(n);
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    s.x[i] = p[0];
    s.y[i] = p[1];
  }

  vtkPointData* pd = poly->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = pd->GetArray(a);
    if (!arr || !arr->GetName()) continue;
    if (arr->GetNumberOfTuples() != n)
      throw std::runtime_error(path + ": array '" + arr->GetName() + "' has " +
                               std::to_string(arr->GetNumberOfTuples()) + " tuples for " + std::to_string(n) +
                               " points");
    SnapshotField f;
    f.name = arr->GetName();
    f.unit = unit_of(f.name);
    f.components = arr->GetNumberOfComponents();
    if (arr->HasAComponentName())
      for (int c = 0; c < f.components; ++c) {
        const char* cn = arr->GetComponentName(c);
        f.component_names.push_back(cn ? cn : std::to_string(c));
      }
    else if (f.name == "stress" && f.components == 4)
      f.component_names = s.geometry == Geometry::axisymmetric
                              ? std::vector<std::string>{"rr", "zz", "rz", "tt"}
                              : std::vector<std::string>{"xx", "yy", "xy", "zz"};
    f.data.resize(static_cast<std::size_t>(n) * f.components);
    for (vtkIdType i = 0; i < n; ++i)
      for (int c = 0; c < f.components; ++c) f.data[i * f.components + c] = arr->GetComponent(i, c);
    if (f.name == "spacing" && f.components == 1) s.spacing = f.data;
    if (f.name == "body" && f.components == 1) {
      s.body.resize(f.data.size());
      std::transform(f.data.begin(), f.data.end(), s.body.begin(),
                     [](double v) { return static_cast<int>(std::lround(v)); });
    }
    s.fields.push_back(std::move(f));
  }
  if (s.spacing.size() != static_cast<std::size_t>(n))
    throw std::runtime_error(path + ": no 'spacing' point array (particle diameters are needed to draw)");
  if (s.body.empty()) s.body.assign(n, 0);

  int n_bodies = 0;
  for (int b : s.body) n_bodies = std::max(n_bodies, b + 1);
  for (int b = 0; b < n_bodies; ++b)
    s.body_names.push_back(run && b < static_cast<int>(run->body_names.size()) ? run->body_names[b]
                                                                               : "body" + std::to_string(b));
  return s;
}

Snapshot read_frame(const RunInfo& run, std::size_t k) {
  if (k >= run.frames.size())
    throw std::out_of_range("frame " + std::to_string(k) + " of " + run.dir + " does not exist");
  const fs::path file = fs::path(run.dir) / run.frames[k].file;
  Snapshot s = read_vtp(file.string(), &run);
  s.time_s = run.frames[k].time_s;
  return s;
}

}  // namespace csph::render
