// The solver's own .vtp/.pvd writer (src/io/vtp.h, csph_solver) read back by VTK: a Snapshot
// written with csph::write_vtp / csph::write_pvd comes back through vtkXMLPolyDataReader with
// every point, field, component and value as written (doubles bit for bit), and frames.pvd,
// parsed as XML by VTK and by the renderer's parser, lists every frame with its time. Then a
// small real run of configs/rod_impact.json by the csph executable, every frame read back.
#include <catch2/catch.hpp>

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "io/vtp.h"
#include "render/vtp_reader.h"
#include "render_test_support.h"

using namespace csph;
using namespace csph::render::test;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Reads a .vtp with VTK; fails the test on any VTK error or warning.
vtkSmartPointer<vtkPolyData> vtk_read(const fs::path& path) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  std::string messages;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&messages);
  cb->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    if (data) *static_cast<std::string*>(client) += static_cast<const char*>(data);
  });
  reader->AddObserver(vtkCommand::ErrorEvent, cb);
  reader->AddObserver(vtkCommand::WarningEvent, cb);
  REQUIRE(reader->CanReadFile(path.c_str()));
  reader->SetFileName(path.c_str());
  reader->Update();
  INFO(messages);
  REQUIRE(messages.empty());
  vtkSmartPointer<vtkPolyData> poly = reader->GetOutput();
  REQUIRE(poly);
  return poly;
}

// The <DataSet> entries of a .pvd parsed by VTK's XML parser: (timestep, file) in file order.
std::vector<std::pair<double, std::string>> vtk_pvd_entries(const fs::path& path) {
  vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(path.c_str());
  REQUIRE(root);
  std::vector<std::pair<double, std::string>> out;
  CHECK(std::string(root->GetName()) == "VTKFile");
  CHECK(std::string(root->GetAttribute("type")) == "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  REQUIRE(collection);
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    vtkXMLDataElement* e = collection->GetNestedElement(k);
    if (std::string(e->GetName()) != "DataSet") continue;
    REQUIRE(e->GetAttribute("timestep"));
    REQUIRE(e->GetAttribute("file"));
    out.emplace_back(std::strtod(e->GetAttribute("timestep"), nullptr), e->GetAttribute("file"));
  }
  root->Delete();
  return out;
}

// A snapshot of `n` particles in two bodies with every kind of field the solver writes, the
// values random doubles over many orders of magnitude (and of both signs).
Snapshot random_snapshot(std::size_t n, double time, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  const auto value = [&] { return std::ldexp(mantissa(rng), exponent(rng)); };
  Snapshot s;
  s.time_s = time;
  s.step = 1234;
  s.geometry = Geometry::axisymmetric;
  s.body_names = {"left", "right"};
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(std::abs(value()));
    s.y.push_back(value());
    s.spacing.push_back(std::abs(value()));
    s.body.push_back(i % 3 == 0 ? 1 : 0);
  }
  const auto field = [&](const std::string& name, const std::string& unit, int comps,
                         std::vector<std::string> names) {
    SnapshotField f{name, unit, comps, std::move(names), {}};
    for (std::size_t k = 0; k < n * comps; ++k) f.data.push_back(value());
    s.fields.push_back(f);
  };
  field("velocity", "m/s", 3, {});
  field("pressure", "Pa", 1, {});
  field("stress", "Pa", 4, {"rr", "zz", "rz", "tt"});
  field("density", "kg/m^3", 1, {});
  field("internal_energy", "J/kg", 1, {});
  field("normal", "1", 3, {});
  field("boundary", "", 1, {});
  return s;
}

// Checks one .vtp read by VTK against the snapshot that was written.
void check_against(vtkPolyData* poly, const Snapshot& s) {
  const vtkIdType n = static_cast<vtkIdType>(s.size());
  REQUIRE(poly->GetNumberOfPoints() == n);
  CHECK(poly->GetNumberOfVerts() == n);
  bool points_exact = true;
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    points_exact = points_exact && same_bits(p[0], s.x[i]) && same_bits(p[1], s.y[i]) && p[2] == 0.0;
  }
  CHECK(points_exact);
  vtkDataArray* tv = poly->GetFieldData()->GetArray("TimeValue");
  REQUIRE(tv);
  CHECK(same_bits(tv->GetComponent(0, 0), s.time_s));

  vtkPointData* pd = poly->GetPointData();
  CHECK(pd->GetNumberOfArrays() == static_cast<int>(s.fields.size()) + 2);  // + body, spacing
  vtkDataArray* body = pd->GetArray("body");
  REQUIRE(body);
  CHECK(body->GetNumberOfComponents() == 1);
  REQUIRE(body->GetNumberOfTuples() == n);
  vtkDataArray* spacing = pd->GetArray("spacing");
  REQUIRE(spacing);
  REQUIRE(spacing->GetNumberOfTuples() == n);
  bool body_exact = true, spacing_exact = true;
  for (vtkIdType i = 0; i < n; ++i) {
    body_exact = body_exact && body->GetComponent(i, 0) == s.body[i];
    spacing_exact = spacing_exact && same_bits(spacing->GetComponent(i, 0), s.spacing[i]);
  }
  CHECK(body_exact);
  CHECK(spacing_exact);
  for (const auto& f : s.fields) {
    INFO("field " << f.name);
    vtkDataArray* a = pd->GetArray(f.name.c_str());
    REQUIRE(a);
    CHECK(a->GetDataType() == VTK_DOUBLE);
    CHECK(a->GetNumberOfComponents() == f.components);
    REQUIRE(a->GetNumberOfTuples() == n);
    for (std::size_t c = 0; c < f.component_names.size(); ++c) {
      REQUIRE(a->GetComponentName(static_cast<vtkIdType>(c)));
      CHECK(std::string(a->GetComponentName(static_cast<vtkIdType>(c))) == f.component_names[c]);
    }
    bool exact = true;
    for (vtkIdType i = 0; i < n; ++i)
      for (int c = 0; c < f.components; ++c)
        exact = exact && same_bits(a->GetComponent(i, c), f.data[static_cast<std::size_t>(i) * f.components + c]);
    CHECK(exact);
  }
}

}  // namespace

TEST_CASE("the solver's vtp writer reads back through VTK, value for value", "[render][vtp][solver]") {
  std::mt19937_64 rng(20080578);
  const fs::path dir = temp_dir("solver_vtp");
  fs::create_directories(dir / "vtp");
  std::vector<Snapshot> frames;
  std::vector<std::pair<double, std::string>> entries;
  const std::vector<double> times{0.0, 1.0e-6, 2.0000000000000003e-6, 3.1e-6, 1.0 / 3.0 * 1e-5};
  for (std::size_t k = 0; k < times.size(); ++k) {
    frames.push_back(random_snapshot(k == 0 ? 1 : 257, times[k], rng));
    char name[32];
    std::snprintf(name, sizeof name, "vtp/frame_%05zu.vtp", k);
    write_vtp((dir / name).string(), frames.back());
    entries.emplace_back(times[k], name);
  }
  write_pvd((dir / "frames.pvd").string(), entries);

  for (std::size_t k = 0; k < frames.size(); ++k) {
    INFO("frame " << k);
    check_against(vtk_read(dir / entries[k].second), frames[k]);
  }
  const Snapshot& last = frames.back();
  const vtkSmartPointer<vtkPolyData> poly = vtk_read(dir / entries.back().second);
  CHECK(poly->GetPointData()->GetArray("velocity")->GetNumberOfComponents() == 3);
  vtkDataArray* stress = poly->GetPointData()->GetArray("stress");
  REQUIRE(stress->GetNumberOfComponents() == 4);
  CHECK(std::string(stress->GetComponentName(0)) == "rr");
  CHECK(std::string(stress->GetComponentName(1)) == "zz");
  CHECK(std::string(stress->GetComponentName(2)) == "rz");
  CHECK(std::string(stress->GetComponentName(3)) == "tt");

  // frames.pvd: VTK's XML parser and the renderer's parser list every frame, in order, with its time.
  const auto listed = vtk_pvd_entries(dir / "frames.pvd");
  REQUIRE(listed.size() == entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    CHECK(same_bits(listed[k].first, entries[k].first));
    CHECK(listed[k].second == entries[k].second);
  }
  const auto parsed = render::read_pvd((dir / "frames.pvd").string());
  REQUIRE(parsed.size() == entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    CHECK(same_bits(parsed[k].time_s, entries[k].first));
    CHECK(parsed[k].file == entries[k].second);
  }

  // The renderer's reader gets the same snapshot back (geometry from scene.json: the solver's
  // files carry none).
  std::ofstream(dir / "scene.json") << R"({"name": "solver_vtp", "geometry": "axisymmetric",
      "bodies": [{"name": "left"}, {"name": "right"}]})";
  const render::RunInfo run = render::open_run(dir.string());
  const Snapshot back = render::read_frame(run, frames.size() - 1);
  REQUIRE(back.size() == last.size());
  CHECK(back.body == last.body);
  CHECK(back.body_names == last.body_names);
  for (const auto& f : last.fields) {
    const SnapshotField* g = back.find(f.name);
    REQUIRE(g);
    CHECK(g->components == f.components);
    CHECK(g->data == f.data);
  }
}

TEST_CASE("a real csph run's frames all read back through VTK", "[render][vtp][solver][run]") {
  const fs::path out = temp_dir("solver_run") / "rod";
  const std::string cmd = std::string("\"") + CSPH_EXECUTABLE + "\" run \"" + CSPH_SOURCE_DIR +
                          "/configs/rod_impact.json\" --out \"" + out.string() +
                          "\" --set resolution.h=4e-4 --set time.end_s=2e-6 --set time.dt_s=1e-8 "
                          "--no-render --quiet";
  INFO(cmd);
  REQUIRE(std::system(cmd.c_str()) == 0);

  nlohmann::json summary;
  std::ifstream(out / "summary.json") >> summary;
  CHECK(summary["status"] == "completed");
  const long particles = summary["particles"].get<long>();
  CHECK(particles > 100);

  const auto listed = vtk_pvd_entries(out / "frames.pvd");
  REQUIRE(listed.size() == 3);  // 0, 1, 2 µs (output.frame_interval_s = 1 µs)
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(out / "vtp")) files.insert("vtp/" + e.path().filename().string());
  CHECK(files.size() == listed.size());
  for (std::size_t k = 0; k < listed.size(); ++k) {
    INFO("frame " << k << ": " << listed[k].second);
    CHECK(listed[k].first == Approx(k * 1e-6).margin(1e-12));
    CHECK(files.count(listed[k].second) == 1);
    const vtkSmartPointer<vtkPolyData> poly = vtk_read(out / listed[k].second);
    REQUIRE(poly->GetNumberOfPoints() == particles);
    CHECK(poly->GetNumberOfVerts() == particles);
    CHECK(poly->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0) == Approx(listed[k].first).margin(1e-15));
    vtkPointData* pd = poly->GetPointData();
    // The fields docs/scene.md lists for every run, and those of CSPH contact.
    const std::map<std::string, int> expected{
        {"body", 1},      {"spacing", 1},         {"velocity", 3},         {"pressure", 1},
        {"stress", 4},    {"density", 1},         {"internal_energy", 1},  {"smoothing_length", 1},
        {"mass", 1},      {"sound_speed", 1},     {"boundary", 1},         {"colour", 1},
        {"normal", 3},    {"contact_force", 3},   {"penetration", 1}};
    for (const auto& [name, comps] : expected) {
      INFO("field " << name);
      vtkDataArray* a = pd->GetArray(name.c_str());
      REQUIRE(a);
      CHECK(a->GetNumberOfComponents() == comps);
      CHECK(a->GetNumberOfTuples() == particles);
      bool finite = true;
      for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
        for (int c = 0; c < comps; ++c) finite = finite && std::isfinite(a->GetComponent(i, c));
      CHECK(finite);
    }
    vtkDataArray* stress = pd->GetArray("stress");
    REQUIRE(stress->GetNumberOfComponents() == 4);
    CHECK(std::string(stress->GetComponentName(0) ? stress->GetComponentName(0) : "") == "rr");
    CHECK(std::string(stress->GetComponentName(3) ? stress->GetComponentName(3) : "") == "tt");
    // Two rods of equal particle counts; at t = 0 each moves at ±10 m/s toward the other.
    vtkDataArray* body = pd->GetArray("body");
    long right = 0;
    for (vtkIdType i = 0; i < particles; ++i) right += body->GetComponent(i, 0) == 1 ? 1 : 0;
    CHECK(2 * right == particles);
    if (k == 0) {
      vtkDataArray* v = pd->GetArray("velocity");
      bool initial = true;
      for (vtkIdType i = 0; i < particles; ++i)
        initial = initial && v->GetComponent(i, 1) == (body->GetComponent(i, 0) == 1 ? -10.0 : 10.0);
      CHECK(initial);
    }
  }
  // The renderer reads the run too.
  const render::RunInfo run = render::open_run(out.string());
  CHECK(run.name == "rod_impact");
  CHECK(render::read_frame(run, 2).size() == static_cast<std::size_t>(particles));
}
