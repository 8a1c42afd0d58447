// CLI11 definitions of `csph render`, `csph compare`, `csph plot` and `csph outline` (help texts, option
// parsing, error reporting); the work is done by the functions of tools.h.
#include "render/commands.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "io/dir_lock.h"
#include "render/tools.h"

namespace csph::render {

namespace {

// Runs a command body, turning any failure into a message and exit status 2 (bad input, as
// for `csph run`).
template <class Body>
void guarded(const char* command, Body body) {
  try {
    body();
  } catch (const CLI::Error&) {
    throw;
  } catch (const csph::DirLockError& e) {  // another process writes into the directory: as for `csph run`
    std::cerr << "csph " << command << ": error: " << e.what() << '\n';
    throw CLI::RuntimeError(4);
  } catch (const std::exception& e) {
    std::cerr << "csph " << command << ": error: " << e.what() << '\n';
    throw CLI::RuntimeError(2);
  }
}

// Parses "WxH" (16..8192 pixels each way).
std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 5 &&
           std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (x == std::string::npos || !digits(text.substr(0, x)) || !digits(text.substr(x + 1)))
    throw std::runtime_error("--size must look like 1280x720, got '" + text + "'");
  const int w = std::stoi(text.substr(0, x)), h = std::stoi(text.substr(x + 1));
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    throw std::runtime_error("--size " + text + " is outside 16..8192 pixels");
  return {w, h};
}

// The magnification of a PNG for `--dpi D`: D / 96 (96 dpi is a screen's 1x).
double dpi_scale(double dpi) {
  if (!(dpi >= 24.0 && dpi <= 1200.0)) throw std::runtime_error("--dpi must be within 24..1200");
  return dpi / 96.0;
}

constexpr const char* kDpiHelp =
    "PNG resolution: the figure is drawn at DPI/96 times its pixel size, text and lines alike (300 for "
    "print); .pdf/.svg output is vector graphics and needs none";
constexpr const char* kViewHelp =
    "section: the meridian plane (mirrored about the axis); revolved: axisymmetric bodies revolved "
    "about the axis, three quarters drawn, the cut faces coloured by the field, lit (a 3D cut-away)";

constexpr const char* kFieldHelp =
    "Field specs: a scalar field by name (pressure, density, plastic_strain, failed, …); a vector "
    "field's magnitude (velocity) or one component by name or index (velocity.z, velocity.1; "
    "without stored names the components are r,z,theta for axisymmetric runs and x,y,z for plane "
    "strain); stress alone gives its von Mises equivalent, stress.zz one component (rr,zz,rz,tt "
    "or xx,yy,xy,zz).";

void add_render(CLI::App& app) {
  struct State {
    RerenderOptions options;
    std::vector<double> range;
    std::string size = "1280x720";
    bool no_mirror = false;
    std::string view = "section";
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Re-render the PNG frames of a finished run (and movies) from DIR/frames.pvd");
  cmd->add_option("DIR", st->options.dir, "Output directory of a run (holds frames.pvd, vtp/, scene.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option(
         "-f,--field", st->options.fields,
         "Field to render; repeat for more (default: pressure, plastic_strain and failed, those the run has)")
      ->allow_extra_args(false)
      ->type_name("F");
  cmd->add_option("--range", st->range,
                  "Colour range MIN MAX in the field's SI unit (Pa, m/s, …) for every frame; default: "
                  "min/max over the whole run")
      ->expected(2)
      ->type_name("MIN MAX");
  cmd->add_option("--size", st->size, "Frame size in pixels")->type_name("WxH")->capture_default_str();
  cmd->add_flag("--movie", st->options.movie,
                "Also assemble DIR/movie_<field>.mp4 with ffmpeg (libx264, yuv420p)");
  cmd->add_flag("--gif", st->options.gif, "Also assemble DIR/movie_<field>.gif with ffmpeg");
  cmd->add_option("--fps", st->options.fps, "Frames per second of the movies")
      ->check(CLI::Range(1, 240))
      ->capture_default_str();
  cmd->add_flag("--no-mirror", st->no_mirror, "Draw axisymmetric runs as the half plane r >= 0 only");
  cmd->add_option("--view", st->view, kViewHelp)
      ->check(CLI::IsMember({"section", "revolved"}))
      ->capture_default_str()
      ->type_name("VIEW");
  cmd->footer(
      std::string(
          "Writes DIR/png/<field>_<NNNNN>.png (with --view revolved DIR/png/<field>_revolved_<NNNNN>.png, "
          "the region of the scene's output.render.region if it has one) for every frame listed in DIR/frames.pvd (NNNNN = frame "
          "index), replacing frames drawn during the run. All frames share one colour range per field and "
          "one camera region that holds the bodies throughout, so a movie does not flicker or jump. "
          "Axisymmetric runs are mirrored about the axis to show the full cross-section.\n") +
      kFieldHelp +
      "\nIf ffmpeg is not on PATH, --movie/--gif print a warning, keep the PNGs and exit 0.\n"
      "Example: csph render runs/rod_impact --field pressure --field velocity.z --movie");
  cmd->callback([st] {
    guarded("render", [&] {
      RerenderOptions o = st->options;
      if (o.fields.size() > 1 && !st->range.empty())
        throw std::runtime_error("--range applies to one field: give a single --field with it");
      if (!st->range.empty()) o.range = Range{st->range[0], st->range[1]};
      std::tie(o.width, o.height) = parse_size(st->size);
      o.mirror_axis = !st->no_mirror;
      o.revolved = st->view == "revolved";
      rerender_run(o);
    });
  });
}

void add_compare(CLI::App& app) {
  struct State {
    CompareOptions options;
    std::string time;
    std::vector<std::string> times;
    std::string experiment, profile;
    std::vector<double> region, range;
    std::string view = "section";
    double dpi = 96.0;
    bool no_mirror = false;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd =
      app.add_subcommand("compare", "Draw several runs side by side at one time (or a time sequence), scale and colour range");
  cmd->add_option("DIRS", st->options.dirs,
                  "Output directories of the runs (two or more; one is enough with --experiment or --times)")
      ->required()
      ->check(CLI::ExistingDirectory)
      ->type_name("DIR_A DIR_B [DIR_C…]");
  auto* time = cmd->add_option("-t,--time", st->time,
                               "Simulated time to show, in s unless a unit follows: 6.1e-6, 6.1us, 0.5ms")
                   ->type_name("T");
  auto* times = cmd->add_option("--times", st->times,
                                "A time sequence: each run at each of these times, comma-separated (0,5us,20us); "
                                "runs as rows, times as columns, each panel titled with its time")
                    ->delimiter(',')
                    ->allow_extra_args(false)
                    ->type_name("T1,T2,…");
  time->excludes(times);
  cmd->add_option("-f,--field", st->options.field, "Field to colour the particles by")
      ->required()
      ->type_name("F");
  cmd->add_option("-o,--out", st->options.out,
                  "Figure to write: .png, or .pdf/.svg/.eps as vector graphics (text and lines as such, the "
                  "particles a raster image)")
      ->required()
      ->type_name("FIG.png");
  auto* exp = cmd->add_option("--experiment", st->experiment,
                              "Photograph (PNG or JPEG) added as the last panel, at the same scale")
                  ->check(CLI::ExistingFile)
                  ->type_name("PHOTO.png");
  auto* scale = cmd->add_option("--scale", st->options.mm_per_px, "Scale of the photograph, mm per pixel")
                    ->check(CLI::PositiveNumber)
                    ->type_name("MM_PER_PX");
  exp->needs(scale);
  scale->needs(exp);
  cmd->add_option("--profile", st->profile,
                  "Shape overlaid on the simulated panels: a digitised CSV with header r_mm,z_mm, or a run's\n"
                  "DIR/profile_<body>.csv (r_mm,z_upper_mm,z_lower_mm, drawn as its outline)")
      ->check(CLI::ExistingFile)
      ->type_name("SHAPE.csv");
  cmd->add_option("--label", st->options.labels,
                  "Title of a run's panel instead of its name; give one per run, in order")
      ->allow_extra_args(false)
      ->type_name("NAME");
  cmd->add_option("--panel-height", st->options.panel_height, "Height of a row of panels in pixels")
      ->capture_default_str();
  cmd->add_flag("--no-mirror", st->no_mirror, "Draw axisymmetric runs as the half plane r >= 0 only");
  cmd->add_option("--view", st->view, kViewHelp)
      ->check(CLI::IsMember({"section", "revolved"}))
      ->capture_default_str()
      ->type_name("VIEW");
  cmd->add_option("--region", st->region,
                  "Region of the meridian plane to show, in mm (the colour range is that of the particles in "
                  "it; a revolved view revolves only what lies in it); default: all bodies")
      ->expected(4)
      ->type_name("XMIN XMAX YMIN YMAX");
  cmd->add_option("--range", st->range,
                  "Colour range MIN MAX in the field's SI unit (Pa, m/s, …); default: the field's over all panels")
      ->expected(2)
      ->type_name("MIN MAX");
  cmd->add_flag("--outline", st->options.outline,
                "Draw each body's outline (csph outline) in magenta over its panel, and the first run's over "
                "the photograph");
  cmd->add_option("--dpi", st->dpi, kDpiHelp)->capture_default_str()->type_name("DPI");
  cmd->footer(
      std::string(
          "Each run shows its frame nearest T (the command refuses a run with no frame within half its "
          "output interval of T) and is labelled with its name (\"name\" in DIR/scene.json, else the "
          "directory name) or its --label. The colour range spans the field over all panels; the region holds all "
          "bodies. Runs of different geometries (axisymmetric, plane_strain) are refused. The photograph "
          "is centred in its panel at MM_PER_PX; the profile is mirrored like the particles.\n") +
      kFieldHelp +
      "\nExamples:\n"
      "  csph compare runs/fine runs/coarse --time 6.1us --field pressure --out cmp.png\n"
      "  csph compare runs/bp_rsph runs/bp_csph --times 0,20us,60us --field plastic_strain --region -12 12 -14 8 "
      "--out seq.pdf\n"
      "  csph compare runs/bp_csph --time 60us --field pressure --view revolved --region -10 10 -14 8 --out 3d.png");
  cmd->callback([st, time, times] {
    guarded("compare", [&] {
      CompareOptions o = st->options;
      if (!time->count() && !times->count()) throw std::runtime_error("give --time T or --times T1,T2,…");
      if (time->count()) o.time_s = parse_time(st->time);
      for (const auto& t : st->times) o.times_s.push_back(parse_time(t));
      if (st->region.size() == 4)
        o.region = Region{st->region[0] * 1e-3, st->region[1] * 1e-3, st->region[2] * 1e-3, st->region[3] * 1e-3};
      if (st->range.size() == 2) o.range = Range{st->range[0], st->range[1]};
      o.revolved = st->view == "revolved";
      o.panel_height = static_cast<int>(std::lround(o.panel_height * dpi_scale(st->dpi)));
      if (!st->experiment.empty()) o.experiment = st->experiment;
      if (!st->profile.empty()) o.profile = st->profile;
      o.mirror_axis = !st->no_mirror;
      compare_runs(o);
    });
  });
}

void add_plot(CLI::App& app) {
  struct State {
    PlotOptions options;
    std::string size = "1280x720";
    std::string profile_at;
    std::vector<double> yrange;
    double dpi = 96.0;
    bool near_axis = false, all_particles = false;
    double fit_p = 0.0, fit_a = 0.0;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "Plot history.csv columns of one or more runs against time, a field along the axis, or a study.csv column "
      "against a varied key (PNG, PDF, SVG)");
  auto* dirs = cmd->add_option("DIRS", st->options.dirs,
                               "Output directories of runs (hold history.csv; frames.pvd for --profile-at); several "
                               "are overlaid in one chart. Not with --study")
                   ->check(CLI::ExistingDirectory)
                   ->type_name("DIR [DIR…]");
  cmd->add_option("-y,--y", st->options.y,
                  "Column to plot (a field spec with --profile-at); repeat for more (at most two different "
                  "units; with --profile-at, fields of one unit)")
      ->required()
      ->allow_extra_args(false)
      ->type_name("COLUMN");
  auto* xopt = cmd->add_option("-x,--x", st->options.x,
                               "Column for the horizontal axis; with --study a --vary key (KEY[k]: component k of "
                               "its array values, the Euclidean norm without) or a numeric study.csv column")
                   ->capture_default_str()
                   ->type_name("COLUMN");
  cmd->add_option("--label", st->options.labels,
                  "Legend name of a run, replacing its name; give one per DIR, in order (with --study, once: "
                  "the simulated points)")
      ->allow_extra_args(false)
      ->type_name("NAME");
  cmd->add_option("--theory", st->options.theory, "Overlay a closed-form solution: rod1d")
      ->check(CLI::IsMember({"rod1d"}))
      ->type_name("NAME");
  auto* at = cmd->add_option("--profile-at", st->profile_at,
                             "Profile mode: plot the --y fields along the axis in the frame nearest T (6e-6, "
                             "12us, …) instead of history columns")
                 ->type_name("T");
  auto* near = cmd->add_flag("--near-axis", st->near_axis,
                             "With --profile-at: only the particles of the first row, |r| < 0.75 spacing "
                             "(default for axisymmetric runs along z)");
  auto* all = cmd->add_flag("--all-particles", st->all_particles,
                            "With --profile-at: every particle, drawn as points (default for plane strain)");
  near->excludes(all);
  auto* along = cmd->add_option("--along", st->options.along,
                                "With --profile-at: coordinate of the horizontal axis, z (axial; y in plane "
                                "strain) or r (x)")
                    ->check(CLI::IsMember({"z", "y", "r", "x"}))
                    ->capture_default_str()
                    ->type_name("AXIS");
  auto* csv = cmd->add_option("--csv", st->options.csv,
                              "With --profile-at: also write the plotted points as CSV; with --study --fit: the "
                              "fitted parameters")
                  ->type_name("POINTS.csv");
  auto* study = cmd->add_option("--study", st->options.study,
                                "Study mode: plot --y COLUMN of DIR/study.csv (csph study --out DIR) against --x KEY, "
                                "one point a completed run")
                    ->type_name("DIR");
  study->excludes(dirs);
  auto* measured = cmd->add_option("--measured", st->options.measured,
                                   "With --study: measured points drawn as other markers, a CSV of two columns "
                                   "(impact speed, residual speed, in the study's units: m/s) under a header")
                       ->type_name("POINTS.csv");
  auto* measured_label = cmd->add_option("--measured-label", st->options.measured_label,
                                         "Legend name of the --measured points")
                             ->capture_default_str()
                             ->type_name("TEXT");
  auto* fit = cmd->add_option("--fit", st->options.fit,
                              "With --study: fit the simulated points and draw the curve: recht_ipson "
                              "(v_r = a (v_i^p - v_bl^p)^(1/p) above the ballistic limit v_bl, 0 below)")
                  ->check(CLI::IsMember({"recht_ipson"}))
                  ->type_name("NAME");
  auto* negate = cmd->add_flag("--negate-y", st->options.negate_y,
                               "With --study: plot (and fit) minus the --y column, e.g. a final velocity along -z "
                               "as the residual speed of an impact in -z");
  auto* fit_p = cmd->add_option("--fit-p", st->fit_p, "With --fit recht_ipson: fix the exponent p (2: Recht and "
                                                      "Ipson's own); default free in [1, 4]")
                    ->type_name("P");
  auto* fit_a = cmd->add_option("--fit-a", st->fit_a, "With --fit recht_ipson: fix a (m_p/(m_p + m_plug)); "
                                                      "default free")
                    ->type_name("A");
  auto* keep_unhealthy = cmd->add_flag("--keep-unhealthy", st->options.keep_unhealthy,
                                       "With --fit: fit runs whose study.csv health is \"fail: ...\" too (warned of "
                                       "on stderr); without it the fit refuses them, naming each");
  cmd->add_option("-o,--out", st->options.out,
                  "Figure to write (default FIRST_DIR/plot_<first column>.png, with --profile-at "
                  "FIRST_DIR/profile_<field>_<T>us.png, with --study DIR/plot_<column>.png)")
      ->type_name("FIG.png");
  cmd->add_option("--title", st->options.title, "Title above the chart (profile mode default: the time)")
      ->type_name("TEXT");
  cmd->add_option("--ylabel", st->options.ylabel, "Title of the vertical (left) axis")->type_name("TEXT");
  auto* legend = cmd->add_option("--legend", st->options.legend, "Legend position (--study: default top-left)")
      ->check(CLI::IsMember({"top-right", "top-left", "top", "bottom-right", "bottom-left", "bottom"}))
      ->capture_default_str()
      ->type_name("WHERE");
  cmd->add_option("--yrange", st->yrange, "Range of the vertical (left) axis, in its display unit (MPa for Pa)")
      ->expected(2)
      ->type_name("MIN MAX");
  cmd->add_option("--size", st->size, "Figure size in pixels (at 96 dpi)")->type_name("WxH")->capture_default_str();
  cmd->add_option("--dpi", st->dpi, kDpiHelp)->capture_default_str()->type_name("DPI");
  cmd->footer(
      std::string(
          "The figure is a PNG, or vector graphics for an --out ending in .pdf, .svg or .eps (VTK's GL2PS "
          "exporter: text stays text, lines stay lines).\n"
          "History mode. Units come from the column names: _mps m/s, _Pa (plotted in MPa), _N, _J, _s "
          "(plotted in µs). Time columns are in seconds and plotted in µs. With several DIRs every "
          "column of every run is drawn, labelled \"<run>: <column>\"; the run is \"name\" in "
          "DIR/scene.json, else the directory name, and runs sharing a name are labelled by their "
          "directory names (or give --label once per DIR).\n"
          "--theory rod1d overlays the 1D elastic-wave solution of two equal rods in symmetric impact, read "
          "from DIR/scene.json: L = bodies[k].shape.length, c = sqrt(E/rho0) from "
          "materials[bodies[k].material] (youngs_modulus, density), v = |bodies[0].velocity[1]|; impact "
          "at t = 0. Columns: probe.<name>.vz_mps and probe.<name>.stress_zz_Pa of a probe whose \"body\" "
          "is one of the rods, at mid-length: velocity +v (the body's initial direction) until L/(2c), 0 "
          "until 3L/(2c), then -v; axial stress 0, then -rho0*c*v between L/(2c) and 3L/(2c), then 0. "
          "<rod>.mean_vz_mps of a run with CSPH contact: linear from +v to -v over the contact 2L/c, then "
          "-v (the rods separate); runs with contact.method rsph or none get no such line. Runs sharing "
          "a theory line get it once.\n"
          "Profile mode (--profile-at T): each run's frame nearest T (refused if none lies within half its "
          "frame interval); the particles of each body sorted along z (the .vtp point's second "
          "coordinate), plotted in mm against the --y field in its display unit, one curve per body "
          "labelled with the body's name; with several DIRs one colour per run, labelled with the run. "
          "Axisymmetric runs use the first row of particles (|r| < 0.75 spacing) unless --all-particles. "
          "--theory rod1d adds the 1D solution along both rods at the frame's time, for velocity.z and "
          "stress.zz. --csv writes <axis>_mm, the fields in SI units, body (and run, with several "
          "DIRs), one row per plotted particle.\n"
          "Study mode (--study DIR): one point per run of DIR/study.csv whose status is completed, --y COLUMN "
          "(any numeric column: a check's <name>.value, wall_s, …) against --x KEY (a --vary key; a key whose "
          "values are arrays, such as bodies.0.velocity = [0,-200], is plotted as the Euclidean norm, "
          "bodies.0.velocity[1] as its component 1). Other runs, and runs without a value, are left out and "
          "listed on stderr. Units from the names as in history mode, a key ending in velocity in m/s. "
          "--measured adds measured points as squares. --fit recht_ipson fits the simulated points by least "
          "squares on v_r with v_r = a (v_i^p - v_bl^p)^(1/p) for v_i > v_bl, 0 below (Recht and Ipson, J. "
          "Appl. Mech. 30 (1963) 384-390: p = 2, a = m_p/(m_p + m_plug); here a and p are free unless "
          "--fit-a/--fit-p), v_bl searched between the highest speed that did not perforate (v_r <= 0) and the "
          "lowest that did; draws the curve and a dash-dotted line at v_bl, prints a, p, v_bl and the rms residual "
          "and the bracket's midpoint and half-width, and with --csv writes "
          "a,p,v_bl,rms,runs,perforated,search_lo,search_hi,a_free,p_free,midpoint,half_width (SI units). "
          "The fit needs impact speeds >= 0 (the norm, or a positive component) and residual speeds along the "
          "impact (--negate-y turns a final velocity along -z into one). It refuses a study whose fitted runs "
          "include one whose health column (csph study: escaped particles, overlap past one spacing, energy "
          "error or created energy past 1 %) starts with \"fail\", naming the run, its impact speed and the "
          "reasons, unless --keep-unhealthy (then it warns on stderr and fits); a study.csv without a health "
          "column is fitted as it is.\n") +
      kFieldHelp +
      "\nExamples:\n"
      "  csph plot runs/rod_impact --y probe.left_mid.vz_mps --y probe.right_mid.vz_mps --theory rod1d\n"
      "  csph plot runs/rod_csph runs/rod_rsph --label CSPH --label RSPH --y left.mean_vz_mps "
      "--y right.mean_vz_mps --theory rod1d --out fig8.png\n"
      "  csph plot runs/rod_csph runs/rod_rsph --profile-at 12us --y velocity.z --out fig9.png --csv "
      "fig9.csv\n"
      "  csph plot --study runs/plate --x bodies.0.velocity --y residual.value --fit recht_ipson "
      "--measured tests.csv --out vr.pdf");
  cmd->callback([st, xopt, at, near, all, along, csv, study, measured, measured_label, fit, fit_p, fit_a, negate, legend,
                 keep_unhealthy] {
    guarded("plot", [&] {
      PlotOptions o = st->options;
      std::tie(o.width, o.height) = parse_size(st->size);
      const double k = dpi_scale(st->dpi);
      o.width = static_cast<int>(std::lround(o.width * k));
      o.height = static_cast<int>(std::lround(o.height * k));
      if (st->yrange.size() == 2) o.yrange = std::array<double, 2>{st->yrange[0], st->yrange[1]};
      if (study->count()) {
        for (const auto* opt : {at, near, all, along})
          if (opt->count()) throw std::runtime_error(opt->get_name() + " applies to profiles, not to --study");
        if (!xopt->count()) throw std::runtime_error("--study needs --x KEY: a varied key or a column of study.csv");
        if (o.labels.size() > 1)
          throw std::runtime_error("--label with --study names the simulated points: give it once");
        if (measured_label->count() && !measured->count())
          throw std::runtime_error("--measured-label names the --measured points: give --measured FILE.csv with it");
        if (fit_p->count()) o.fit_p = st->fit_p;
        if (fit_a->count()) o.fit_a = st->fit_a;
        if (!legend->count()) o.legend = "top-left";  // a rising curve leaves the top left free
        plot_study_column(o);
        return;
      }
      for (const auto* opt : {measured, measured_label, fit, fit_p, fit_a, negate, keep_unhealthy})
        if (opt->count()) throw std::runtime_error(opt->get_name() + " applies to study plots: give --study DIR with it");
      if (o.dirs.empty()) throw std::runtime_error("give the run directories DIR… (or --study DIR)");
      if (at->count()) {
        o.profile_at_s = parse_time(st->profile_at);
        if (xopt->count()) throw std::runtime_error("--x does not apply with --profile-at (the axis is --along)");
        if (near->count()) o.near_axis = true;
        if (all->count()) o.near_axis = false;
        plot_profile(o);
        return;
      }
      for (const auto* opt : {near, all, along, csv})
        if (opt->count())
          throw std::runtime_error(opt->get_name() + " applies to profiles: give --profile-at T with it");
      plot_history(o);
    });
  });
}

void add_outline(CLI::App& app) {
  struct State {
    std::string dir, time, out;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand("outline", "Write the outline of each body at one time as CSV");
  cmd->add_option("DIR", st->dir, "Output directory of a run (holds frames.pvd)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("-t,--time", st->time, "Simulated time, in s unless a unit follows: 0, 60us, 0.3ms")
      ->required()
      ->type_name("T");
  cmd->add_option("-o,--out", st->out, "Directory for the CSV files (default DIR)")->type_name("OUT_DIR");
  cmd->footer(
      "Writes OUT_DIR/outline_<body>_<T>us.csv for the frame nearest T (refused if none lies within half the "
      "frame interval): header r_mm,z_mm (x_mm,y_mm in plane strain), the body's outline as one polyline "
      "in mm. The outline is the 1/2 contour of a colour function (each particle a Gaussian of width half "
      "its spacing, summing to 1 inside a body), so it lies half a spacing beyond the outermost particle "
      "centres, where the body's surface is; an axisymmetric outline runs in r >= 0 from the axis round the "
      "body back to the axis. Only the longest piece of a body's outline is written (fragments are left "
      "out). The file is what `csph compare --profile` overlays.\n"
      "Example: csph outline runs/bp_csph --time 300us   # runs/bp_csph/outline_plate_300us.csv, …_ball_…");
  cmd->callback([st] {
    guarded("outline", [&] {
      for (const auto& p : write_outlines(st->dir, parse_time(st->time), st->out))
        std::cout << "csph outline: wrote " << p << '\n';
    });
  });
}

}  // namespace

void add_commands(CLI::App& app) {
  add_render(app);
  add_compare(app);
  add_plot(app);
  add_outline(app);
}

}  // namespace csph::render
