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
#include "run/for_render.h"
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
  bool revolved = false;  // 3D cut-away views: DIR/png/<field>_revolved_<NNNNN>.png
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
  // A time sequence: every run at each of these times, runs as rows and times as columns
  // (one run: a row of panels), each panel titled with its time. Takes precedence over time_s.
  std::vector<double> times_s;
  std::string field;
  std::string out;                        // figure path: .png, or .pdf/.svg (vector graphics)
  std::optional<std::string> experiment;  // photograph shown as a last panel
  double mm_per_px = 0.0;                 // its scale
  std::optional<std::string> profile;     // CSV of r_mm,z_mm overlaid on simulated panels
  std::vector<std::string> labels;        // panel titles, one per run (default: the run names)
  bool mirror_axis = true;
  int panel_height = 720;
  std::optional<Region> region;  // meridian-plane region to show (m); default: all bodies
  std::optional<Range> range;    // colour range (SI); default: the field's over the panels
  bool revolved = false;         // 3D cut-away views of axisymmetric runs (FrameSpec::revolved)
  bool outline = false;          // each body's outline (outline.h) over its panel and the photograph
};

// Renders the runs' frames nearest `time_s` side by side at one scale and colour range.
// Refuses runs of different geometries and times with no frame within half an interval.
void compare_runs(const CompareOptions& options);

// Index of the frame of `run` nearest `time_s`; throws if none lies within half the run's
// typical frame interval (the median spacing of its output times).
std::size_t nearest_frame(const RunInfo& run, double time_s);

// The geometry of a run: scene.json's, else that of its first frame.
Geometry run_geometry(const RunInfo& run);

// Digitised profile from a CSV with header `r_mm,z_mm` (or a run's profile_<body>.csv); points
// in m (io/run_files.h).
using csph::read_profile_csv;
// ---- csph outline DIR --time T ------------------------------------------------------------

// Writes OUT_DIR/outline_<body>_<T>us.csv (outline.h) for each body of the frame of `dir`
// nearest `time_s` and returns the paths; OUT_DIR defaults to DIR.
std::vector<std::string> write_outlines(const std::string& dir, double time_s, const std::string& out_dir = "");

// ---- csph plot DIR… --y COLUMN … / csph plot DIR… --profile-at T --y FIELD … -----------

struct PlotOptions {
  std::string dir;                  // the run, when `dirs` is empty
  std::vector<std::string> dirs;    // runs overlaid in one chart (takes precedence over `dir`)
  std::vector<std::string> labels;  // one per run, replacing its name in the legend
  std::vector<std::string> y;       // history columns; field specs in profile mode
  std::string x = "time_s";
  std::string theory;  // "" or "rod1d"
  std::string out;     // default <first run>/plot_<first y>.png (profile_<y>_<t>us.png)
  std::string title;   // chart title (default none; the profile time in profile mode)
  std::string ylabel;  // left axis title (default from the columns / field)
  std::string legend = "top-right";  // top-right, top-left, bottom-right, bottom-left, top, bottom
  std::optional<std::array<double, 2>> yrange;  // left axis range in display units (m/s, MPa, …)
  int width = 1280;   // pixels (× scale in a PNG); a .pdf/.svg --out is vector graphics
  int height = 720;

  // Profile mode: a field along a line of particles of the frame nearest this time.
  std::optional<double> profile_at_s;
  std::optional<bool> near_axis;  // only the first row |x| < 0.75 spacing; default: axisymmetric along z
  std::string along = "z";        // "z" or "y" (the axial coordinate), "r" or "x"
  std::string csv;                // also write the plotted points here (study mode: the fit)

  // Study mode: one study.csv column (y, a single one) against a column or a varied key (x;
  // "key[k]" for component k of array values, the Euclidean norm without).
  std::string study;                      // a `csph study` output directory (holds study.csv)
  std::string measured;                   // CSV of measured points: a header, then x,y rows
  std::string measured_label = "measured";
  std::string fit;                        // "" or "recht_ipson" (run/ballistic.h)
  std::optional<double> fit_p, fit_a;     // fix the fit's p or a (default: free)
  bool negate_y = false;                  // plot (and fit) −y: a velocity along −z as a speed
  bool keep_unhealthy = false;            // fit runs whose study.csv health is "fail: …" (with a warning)
};

// Draws a line chart of the runs' history.csv columns (off-screen VTK charts) to a PNG and
// returns its path; with `profile_at_s`, draws plot_profile instead, with `study`
// plot_study_column.
std::string plot_history(const PlotOptions& options);

// What plot_study_column drew: the figure, the fit (with `fit`), the runs plotted and those
// left out ("run_003 (status unstable)").
struct StudyFigure {
  std::string out;
  std::optional<csph::RechtIpsonFit> fit;
  std::vector<std::string> plotted, left_out;
};
// Study mode (`options.study`): the completed runs of DIR/study.csv, y against x, as points; the
// measured points as other markers; with fit "recht_ipson" the fitted curve and a vertical line
// at v_bl, the fit printed to stdout (and written to `csv`). Runs not completed, or without a
// finite value in x or y, are left out and reported on stderr. The fit refuses (throws) when a
// plotted run's `health` column starts with "fail", naming the runs, unless `keep_unhealthy`
// (then a warning on stderr); a study.csv without a health column is fitted as before.
StudyFigure plot_study_column(const PlotOptions& options);

// Profile mode: the fields along z (or r) of the frame nearest `profile_at_s` of each run, one
// curve per body, optionally with the rod theory and a CSV of the points.
std::string plot_profile(const PlotOptions& options);

// Legend names of runs: `labels` if given (one per run), else each run's scene.json "name",
// else its directory name; runs sharing a name are told apart by their directory names.
std::vector<std::string> run_labels(const std::vector<std::string>& dirs,
                                    const std::vector<std::string>& labels = {});

// The points of one body along a line of particles: coordinate `s` (m) and value (SI).
struct ProfileCurve {
  int body = 0;
  std::string body_name;
  std::vector<double> s;
  std::vector<double> value;
};
// Particles of `snap` of each body, sorted along the axial (second) coordinate, or the radial
// (first) one if `!along_axial`; with `near_axis`, only those with |x| < 0.75 × spacing. The
// field spec as for `csph render`. Throws std::runtime_error if the field is absent or bad.
std::vector<ProfileCurve> extract_profile(const Snapshot& snap, const std::string& spec, bool near_axis,
                                          bool along_axial = true);

// A CSV of named numeric columns (io/run_files.h).
using History = csph::CsvTable;
inline History read_history_csv(const std::string& path) { return csph::read_csv_table(path); }

// How a column is plotted, from its name's unit suffix: `_mps` m/s, `_Pa` MPa, `_N` N,
// `_J` J, `_s` µs; no known suffix: no unit.
struct ColumnUnit {
  std::string quantity;  // the name without its suffix
  std::string unit;      // display unit
  double scale = 1.0;    // display value = SI value × scale
};
ColumnUnit column_unit(const std::string& column);

// ---- csph study: error against wall time -------------------------------------------------

// Points of one series: a run's wall time (s) and a |relative error|.
struct StudySeries {
  std::string name;
  std::vector<double> wall_s;
  std::vector<double> error;
};
struct StudyPlot {
  std::vector<StudySeries> checks;  // one series a check, drawn as points
  StudySeries front;                // the Pareto front, drawn as a line through its points
  int width = 1280;
  int height = 720;
};
// Draws |relative error| (%) against wall time (s) on log axes to a PNG; errors below 1e-5
// are drawn at 1e-5 (a log axis has no zero).
void plot_study(const StudyPlot& plot, const std::string& png_path);

// Parses a time such as "6.1e-6", "6.1us", "6.1 µs", "0.5ms", "2e-6 s" into seconds.
double parse_time(const std::string& text);

}  // namespace csph::render
