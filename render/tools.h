// Off-line tools behind `csph render`, `csph compare` and `csph plot`, callable without the
// command line (tests use them). Each throws std::runtime_error with a message meant for the
// user when its input is bad.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "render/field_view.h"
#include "render/vtp_reader.h"

namespace csph::render {

// ---- csph render DIR -----------------------------------------------------------------------

struct RerenderOptions {
  std::string dir;
  std::vector<std::string> fields;  // empty: RenderRequest's defaults that the run has
  std::optional<Range> range;       // SI; default: min/max over the whole run
  int width = 1280;
  int height = 720;
  bool mirror_axis = true;
  bool movie = false;  // DIR/movie_<field>.mp4 (libx264, yuv420p)
  bool gif = false;    // DIR/movie_<field>.gif
  int fps = 25;
};

// Re-renders DIR/png/<field>_<NNNNN>.png from DIR/frames.pvd, with one colour range and one
// camera region for the whole run, then assembles the movies asked for. A missing ffmpeg is
// a warning (the PNGs stay). Returns the number of PNG files written.
long rerender_run(const RerenderOptions& options);

// Colour range for values spanning r: r itself, or a sensible span around a constant.
Range usable_range(const Range& r);

// True if an executable named `program` is on PATH.
bool on_path(const std::string& program);

// ---- csph compare DIR_A DIR_B … -----------------------------------------------------------

struct CompareOptions {
  std::vector<std::string> dirs;
  double time_s = 0.0;
  std::string field;
  std::string out;                        // figure path (PNG)
  std::optional<std::string> experiment;  // photograph shown as a last panel
  double mm_per_px = 0.0;                 // its scale
  std::optional<std::string> profile;     // CSV of r_mm,z_mm overlaid on simulated panels
  bool mirror_axis = true;
  int panel_height = 720;
};

// Renders the runs' frames nearest `time_s` side by side at one scale and colour range.
// Refuses runs of different geometries and times with no frame within half an interval.
void compare_runs(const CompareOptions& options);

// Index of the frame of `run` nearest `time_s`; throws if none lies within half the run's
// typical frame interval (the median spacing of its output times).
std::size_t nearest_frame(const RunInfo& run, double time_s);

// The geometry of a run: scene.json's, else that of its first frame.
Geometry run_geometry(const RunInfo& run);

// Digitised profile from a CSV with header `r_mm,z_mm`; returns points in m.
std::vector<std::array<double, 2>> read_profile_csv(const std::string& path);

// ---- csph plot DIR --y COLUMN … ----------------------------------------------------------

struct PlotOptions {
  std::string dir;
  std::vector<std::string> y;
  std::string x = "time_s";
  std::string theory;  // "" or "rod1d"
  std::string out;     // default DIR/plot_<first y>.png
  int width = 1280;
  int height = 720;
};

// Draws a line chart of DIR/history.csv columns (off-screen VTK charts) to a PNG and returns
// its path.
std::string plot_history(const PlotOptions& options);

// A CSV of named numeric columns.
struct History {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // values[c][row]
  const std::vector<double>* column(const std::string& name) const;
};
History read_history_csv(const std::string& path);

// How a column is plotted, from its name's unit suffix: `_mps` m/s, `_Pa` MPa, `_N` N,
// `_J` J, `_s` µs; no known suffix: no unit.
struct ColumnUnit {
  std::string quantity;  // the name without its suffix
  std::string unit;      // display unit
  double scale = 1.0;    // display value = SI value × scale
};
ColumnUnit column_unit(const std::string& column);

// Parses a time such as "6.1e-6", "6.1us", "6.1 µs", "0.5ms", "2e-6 s" into seconds.
double parse_time(const std::string& text);

}  // namespace csph::render
