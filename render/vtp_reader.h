// vtp_reader: reads a run's output directory (frames.pvd, vtp/*.vtp, scene.json) back into
// Snapshots, for re-rendering, comparison figures and tests.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/snapshot.h"

namespace csph::render {

// One <DataSet> of a ParaView collection (.pvd).
struct PvdEntry {
  double time_s = 0.0;
  std::string file;  // as written, relative to the .pvd's directory
};

// Parses the text of a .pvd file: its <DataSet timestep="…" file="…"/> entries (part 0
// only), sorted by time. Throws std::runtime_error on a malformed collection.
std::vector<PvdEntry> parse_pvd(const std::string& xml_text);
std::vector<PvdEntry> read_pvd(const std::string& pvd_path);

// A run's output directory.
struct RunInfo {
  std::string dir;
  std::string name;                     // scene.json "name", else the directory's name
  std::optional<Geometry> geometry;     // scene.json "geometry"; a frame's field data wins
  std::vector<std::string> body_names;  // scene.json bodies[k].name
  std::vector<PvdEntry> frames;         // DIR/frames.pvd
};

// Opens DIR: reads DIR/frames.pvd and, if present, DIR/scene.json. Throws
// std::runtime_error with a message naming the file at fault.
RunInfo open_run(const std::string& dir);

// Reads one .vtp file (VTK XML PolyData written by the solver: points (x, y, 0), a point-data
// array per field, `spacing` and `body` among them). `run` supplies the geometry and body
// names when the file's field data does not. Every point-data array becomes a SnapshotField
// (units from unit_of); `spacing` and `body` also fill their Snapshot members.
Snapshot read_vtp(const std::string& path, const RunInfo* run = nullptr);

// Frame k of a run, with the time from frames.pvd.
Snapshot read_frame(const RunInfo& run, std::size_t k);

// SI unit of a field known by name ("Pa" for pressure and stress, "m/s" for velocity, …);
// "" for flags, indices and unknown names.
std::string unit_of(const std::string& field_name);

// Parses "axisymmetric" / "plane_strain"; nullopt otherwise.
std::optional<Geometry> parse_geometry(const std::string& text);

}  // namespace csph::render
