// Readers of a run directory's files, without VTK (see run_files.h).
#include "io/run_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "io/files.h"
#include "io/json_reader.h"

namespace csph {

namespace fs = std::filesystem;

namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Opens a regular file for reading (O_NONBLOCK: a FIFO in its place must not hang the open).
int open_regular(const std::string& path, const std::string& what, std::uint64_t& size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw RunFileError(path + ": cannot open the " + what + " file (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const std::string kind = kind_of(st.st_mode);
    ::close(fd);
    throw RunFileError(path + ": expected a " + what + " file, found " + kind);
  }
  size = std::uint64_t(st.st_size);
  return fd;
}

std::string read_fd(int fd, std::uint64_t n, const std::string& path) {
  std::string out(n, '\0');
  std::uint64_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, out.data() + got, n - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      const int e = errno;
      ::close(fd);
      throw RunFileError(path + ": read failed (" + std::strerror(e) + ")");
    }
    if (r == 0) break;  // shrank while reading
    got += std::uint64_t(r);
  }
  ::close(fd);
  out.resize(got);
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The lines of a text, without their line ends ("\n" or "\r\n"); calls f(line, line_no).
template <class F>
void for_each_line(const std::string& text, F&& f) {
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    std::size_t end = nl;
    if (end > pos && text[end - 1] == '\r') --end;
    if (!f(text.substr(pos, end - pos), ++line_no)) return;
    pos = nl + 1;
  }
}

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t pos = 0;
  while (true) {
    const std::size_t c = line.find(',', pos);
    cells.push_back(trim(line.substr(pos, c == std::string::npos ? std::string::npos : c - pos)));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  return cells;
}

// A whole cell as a number (strtod syntax, so also nan and inf, which a blown-up run writes).
bool parse_number(const std::string& cell, double& v) {
  if (cell.empty()) return false;
  char* end = nullptr;
  v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() + cell.size();
}

// The attributes name="value" of one XML start tag's text (after the element name).
std::map<std::string, std::string> xml_attributes(const std::string& tag, const char* element) {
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
    if (end == std::string::npos)
      throw RunFileError(std::string("unterminated attribute in <") + element + tag.substr(0, 200) + ">");
    out[name] = tag.substr(i, end - i);
    i = end + 1;
  }
  return out;
}

// Calls f(attributes) for every start tag <element …> of `xml` (the name followed by a space,
// '/' or '>').
template <class F>
void for_each_tag(const std::string& xml, const std::string& element, F&& f) {
  const std::string open = "<" + element;
  for (std::size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    if (after < xml.size() && !std::isspace(static_cast<unsigned char>(xml[after])) && xml[after] != '/' &&
        xml[after] != '>')
      continue;
    const std::size_t close = xml.find('>', after);
    if (close == std::string::npos) throw RunFileError("unterminated <" + element + "> element");
    f(xml_attributes(xml.substr(after, close - after), element.c_str()));
  }
}

// A count attribute: decimal digits only, at most `limit`.
std::uint64_t count_attribute(const std::map<std::string, std::string>& a, const std::string& name,
                              std::uint64_t fallback, std::uint64_t limit, const std::string& element) {
  const auto it = a.find(name);
  if (it == a.end()) return fallback;
  const std::string& t = it->second;
  if (t.empty() || t.size() > 19 || !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw RunFileError("<" + element + "> " + name + "=\"" + t.substr(0, 40) + "\": expected a whole number");
  const std::uint64_t v = std::strtoull(t.c_str(), nullptr, 10);
  if (v > limit)
    throw RunFileError("<" + element + "> claims " + name + "=" + t + ", more than the memory guard allows (" +
                       std::to_string(limit) + ")");
  return v;
}

}  // namespace

std::string read_regular_file(const std::string& path, std::uint64_t max_bytes, const std::string& what) {
  std::uint64_t size = 0;
  const int fd = open_regular(path, what, size);
  if (size > max_bytes) {
    ::close(fd);
    throw RunFileError(path + ": the " + what + " file is " + std::to_string(size) + " bytes, more than the " +
                       std::to_string(max_bytes) + " it may have");
  }
  return read_fd(fd, size, path);
}

std::string read_file_head(const std::string& path, std::uint64_t max_bytes, const std::string& what,
                           std::uint64_t& file_size) {
  const int fd = open_regular(path, what, file_size);
  return read_fd(fd, std::min(file_size, max_bytes), path);
}

std::string path_in_run_dir(const std::string& dir, const std::string& name, const std::string& source) {
  const std::string shown = "'" + name.substr(0, 200) + "'";
  if (name.empty()) throw RunFileError(source + ": names an empty file name");
  if (std::any_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
    throw RunFileError(source + ": names a file with control characters in its name");
  const fs::path p(name);
  if (p.has_root_directory() || p.has_root_name())
    throw RunFileError(source + ": names " + shown + ", an absolute path; expected a file inside the run directory");
  for (const auto& part : p)
    if (part == "..")
      throw RunFileError(source + ": names " + shown + ", outside the run directory (a '..' component)");
  try {
    const fs::path base = fs::weakly_canonical(fs::path(dir));
    const fs::path full = fs::weakly_canonical(fs::path(dir) / p);
    const auto [b, f] = std::mismatch(base.begin(), base.end(), full.begin(), full.end());
    if (b != base.end())
      throw RunFileError(source + ": names " + shown + ", which resolves to " + full.string() +
                         ", outside the run directory (a symbolic link?)");
  } catch (const fs::filesystem_error& e) {
    throw RunFileError(source + ": names " + shown + ", which cannot be resolved (" + e.code().message() + ")");
  }
  return (fs::path(dir) / p).string();
}

// ---- frames.pvd --------------------------------------------------------------------------

std::vector<PvdEntry> parse_pvd(const std::string& xml_text) {
  if (xml_text.find("Collection") == std::string::npos)
    throw RunFileError("not a ParaView collection (no <Collection> element)");
  std::vector<PvdEntry> entries;
  for_each_tag(xml_text, "DataSet", [&](const std::map<std::string, std::string>& a) {
    if (a.count("part") && a.at("part") != "0") return;
    if (!a.count("file") || a.at("file").empty()) throw RunFileError("<DataSet> without a file attribute");
    PvdEntry e;
    e.file = a.at("file");
    if (a.count("timestep")) {
      const std::string t = trim(a.at("timestep"));
      if (!parse_number(t, e.time_s) || !std::isfinite(e.time_s))
        throw RunFileError("<DataSet> with a bad timestep \"" + t.substr(0, 40) + "\" (expected a finite number)");
    }
    entries.push_back(e);
  });
  std::stable_sort(entries.begin(), entries.end(),
                   [](const PvdEntry& l, const PvdEntry& r) { return l.time_s < r.time_s; });
  return entries;
}

std::vector<PvdEntry> read_pvd(const std::string& pvd_path) {
  const std::string text = read_regular_file(pvd_path, kMaxTextFileBytes, "ParaView collection");
  try {
    return parse_pvd(text);
  } catch (const RunFileError& e) {
    throw RunFileError(pvd_path + ": " + e.what());
  }
}

// ---- the run directory -------------------------------------------------------------------

std::optional<Geometry> parse_geometry(const std::string& text) {
  if (text == "axisymmetric") return Geometry::axisymmetric;
  if (text == "plane_strain") return Geometry::plane_strain;
  return std::nullopt;
}

nlohmann::json parse_json_document(const std::string& text, const std::string& path) {
  try {
    return parse_json_text(text, path);  // depth-limited: a hostile file cannot exhaust the stack
  } catch (const SceneError& e) {
    throw RunFileError(e.what());
  }
}

nlohmann::json read_json_file(const std::string& path, const std::string& what) {
  return parse_json_document(read_regular_file(path, kMaxTextFileBytes, what), path);
}

RunMeta parse_run_scene(const std::string& json_text, const std::string& path) {
  const nlohmann::json j = parse_json_document(json_text, path);
  if (!j.is_object()) throw RunFileError(path + ": expected a JSON object (the run's resolved scene)");
  RunMeta m;
  if (j.contains("name") && j["name"].is_string()) m.name = j["name"].get<std::string>();
  if (j.contains("geometry") && j["geometry"].is_string()) {
    m.geometry = parse_geometry(j["geometry"].get<std::string>());
    if (!m.geometry)
      throw RunFileError(path + ": geometry: expected \"axisymmetric\" or \"plane_strain\", got '" +
                         j["geometry"].get<std::string>().substr(0, 60) + "'");
  }
  if (j.contains("bodies") && j["bodies"].is_array())
    for (const auto& b : j["bodies"])
      m.body_names.push_back(b.is_object() && b.contains("name") && b["name"].is_string()
                                 ? b["name"].get<std::string>()
                                 : "body" + std::to_string(m.body_names.size()));
  return m;
}

RunInfo open_run(const std::string& dir) {
  RunInfo run;
  run.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw RunFileError(dir + " is not a directory");
  run.name = fs::weakly_canonical(fs::path(dir), ec).filename().string();
  if (run.name.empty()) run.name = fs::path(dir).filename().string();
  const fs::path pvd = fs::path(dir) / "frames.pvd";
  if (!fs::exists(fs::symlink_status(pvd, ec)))
    throw RunFileError("no frames.pvd in " + dir + " (is it a csph output directory?)");
  path_in_run_dir(dir, "frames.pvd", dir);
  run.frames = read_pvd(pvd.string());
  if (run.frames.empty()) throw RunFileError(pvd.string() + " lists no frames");
  for (const auto& f : run.frames) path_in_run_dir(dir, f.file, pvd.string());

  const fs::path scene = fs::path(dir) / "scene.json";
  if (fs::exists(fs::symlink_status(scene, ec))) {
    path_in_run_dir(dir, "scene.json", dir);
    RunMeta m = parse_run_scene(read_regular_file(scene.string(), kMaxTextFileBytes, "scene"), scene.string());
    if (!m.name.empty()) run.name = m.name;
    run.geometry = m.geometry;
    run.body_names = std::move(m.body_names);
  }
  return run;
}

// ---- .vtp frames -------------------------------------------------------------------------

VtpHeader check_vtp_header(const std::string& head, std::uint64_t file_size, const std::string& path) {
  try {
    bool polydata = false, compressed = false;
    for_each_tag(head, "VTKFile", [&](const std::map<std::string, std::string>& a) {
      polydata = a.count("type") && a.at("type") == "PolyData";
      compressed = a.count("compressor") && !a.at("compressor").empty();
    });
    if (!polydata) throw RunFileError("expected a VTK XML PolyData file (<VTKFile type=\"PolyData\">)");
    // Every value VTK allocates for is 8 bytes at the most, held about twice (VTK's array and
    // the snapshot): counts past memory_guard_bytes / 16 cannot be read on this machine.
    const std::uint64_t guard = std::uint64_t(memory_guard_bytes() / 16.0);
    VtpHeader h;
    std::uint64_t cells = 0, max_components = 3;
    int pieces = 0;
    for_each_tag(head, "Piece", [&](const std::map<std::string, std::string>& a) {
      ++pieces;
      h.points += count_attribute(a, "NumberOfPoints", 0, guard, "Piece");
      for (const char* c : {"NumberOfVerts", "NumberOfLines", "NumberOfStrips", "NumberOfPolys"})
        cells += count_attribute(a, c, 0, guard, "Piece");
    });
    if (pieces == 0) throw RunFileError("no <Piece> element (expected one with NumberOfPoints)");
    for_each_tag(head, "DataArray", [&](const std::map<std::string, std::string>& a) {
      max_components = std::max(max_components, count_attribute(a, "NumberOfComponents", 1, 64, "DataArray"));
      count_attribute(a, "NumberOfTuples", 0, guard, "DataArray");
    });
    const double values = double(h.points) * double(max_components) + 2.0 * double(cells);
    if (values > double(guard))
      throw RunFileError("claims " + std::to_string(h.points) + " points of up to " + std::to_string(max_components) +
                         " components and " + std::to_string(cells) + " cells, more than the memory guard allows");
    // Uncompressed, every point takes at least 3 bytes (its coordinates, in any encoding).
    if (!compressed && double(h.points) * 3.0 > double(file_size))
      throw RunFileError("claims " + std::to_string(h.points) + " points, more than its " +
                         std::to_string(file_size) + " bytes can hold (truncated or forged?)");
    return h;
  } catch (const RunFileError& e) {
    throw RunFileError(path + ": " + e.what());
  }
}

VtpHeader check_vtp_file(const std::string& path) {
  std::uint64_t size = 0;
  std::string head = read_file_head(path, std::uint64_t(16) << 20, "VTK PolyData (.vtp)", size);
  const std::size_t data = head.find("<AppendedData");
  if (data != std::string::npos) head.resize(data);
  return check_vtp_header(head, size, path);
}

// ---- CSV ---------------------------------------------------------------------------------

const std::vector<double>* CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == name) return &values[c];
  return nullptr;
}

CsvTable parse_csv_table(const std::string& text, const std::string& path) {
  CsvTable t;
  for_each_line(text, [&](const std::string& line, std::size_t line_no) {
    if (line.find_first_not_of(" \t") == std::string::npos) return true;
    if (t.columns.empty()) {
      if (std::count(line.begin(), line.end(), ',') >= std::ptrdiff_t(kMaxCsvColumns))
        throw RunFileError(path + ":" + std::to_string(line_no) + ": more than " + std::to_string(kMaxCsvColumns) +
                           " columns in the header");
      t.columns = split_cells(line);
      t.values.assign(t.columns.size(), {});
      return true;
    }
    const std::vector<std::string> cells = split_cells(line);
    if (cells.size() != t.columns.size())
      throw RunFileError(path + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                         " values for " + std::to_string(t.columns.size()) + " columns");
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      if (!parse_number(cells[c], v))
        throw RunFileError(path + ":" + std::to_string(line_no) + ": '" + cells[c].substr(0, 60) + "' in column " +
                           t.columns[c].substr(0, 60) + " is not a number");
      t.values[c].push_back(v);
    }
    return true;
  });
  if (t.columns.empty()) throw RunFileError(path + " is empty (expected a header row of column names)");
  return t;
}

CsvTable read_csv_table(const std::string& path) {
  return parse_csv_table(read_regular_file(path, kMaxTextFileBytes, "CSV"), path);
}

long TextCsv::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : long(it - columns.begin());
}

TextCsv parse_text_csv(const std::string& text, const std::string& path) {
  TextCsv t;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, was_quoted = false, any = false;
  std::size_t line = 1, row_line = 1;
  const auto end_cell = [&] {
    row.push_back(was_quoted ? cell : trim(cell));
    cell.clear();
    was_quoted = false;
  };
  const auto end_row = [&] {
    end_cell();
    const bool blank = row.size() == 1 && row[0].empty() && !any;
    if (!blank) {
      if (t.columns.empty()) {
        if (row.size() > kMaxCsvColumns)
          throw RunFileError(path + ":" + std::to_string(row_line) + ": more than " + std::to_string(kMaxCsvColumns) +
                             " columns in the header");
        t.columns = row;
      } else {
        if (row.size() != t.columns.size())
          throw RunFileError(path + ":" + std::to_string(row_line) + ": " + std::to_string(row.size()) +
                             " cells for " + std::to_string(t.columns.size()) + " columns");
        t.rows.push_back(row);
        t.lines.push_back(row_line);
      }
    }
    row.clear();
    any = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"' && trim(cell).empty()) {
      quoted = was_quoted = any = true;
      cell.clear();
    } else if (c == ',') {
      any = true;
      end_cell();
    } else if (c == '\n') {
      if (!cell.empty() && cell.back() == '\r') cell.pop_back();
      end_row();
      row_line = ++line;
    } else if (was_quoted) {
      if (c != ' ' && c != '\t' && c != '\r')
        throw RunFileError(path + ":" + std::to_string(line) + ": text after a closing quote");
    } else {
      if (c != ' ' && c != '\t' && c != '\r') any = true;
      cell += c;
    }
  }
  if (quoted) throw RunFileError(path + ":" + std::to_string(row_line) + ": a quote is not closed");
  end_row();
  if (t.columns.empty()) throw RunFileError(path + " is empty (expected a header row of column names)");
  return t;
}

TextCsv read_text_csv(const std::string& path) {
  return parse_text_csv(read_regular_file(path, kMaxTextFileBytes, "CSV"), path);
}

std::string history_rows_up_to(const std::string& text, const std::string& header, long step,
                               const std::string& path) {
  const std::size_t first = text.find('\n');
  if (text.compare(0, first == std::string::npos ? text.size() : first, header) != 0 || first == std::string::npos)
    throw RunFileError(path + ": its header is not this run's columns (expected " + header.substr(0, 80) +
                       "…); cannot append to it");
  std::string out = header + "\n";
  for (std::size_t pos = first + 1, nl; (nl = text.find('\n', pos)) != std::string::npos; pos = nl + 1) {
    const std::string row = text.substr(pos, nl - pos);
    const std::size_t c1 = row.find(',');
    if (c1 == std::string::npos || std::atol(row.c_str() + c1 + 1) > step) break;
    out += row + "\n";
  }
  return out;
}

std::vector<std::array<double, 2>> parse_profile_csv(const std::string& text, const std::string& path) {
  std::size_t columns = 0;  // 2 (r, z) or 3 (r, upper, lower), from the header
  std::vector<std::array<double, 2>> points, lower;
  for_each_line(text, [&](const std::string& raw, std::size_t line_no) {
    const std::string line = trim(raw);
    if (line.empty()) return true;
    if (columns == 0) {
      std::string h;
      for (char c : line)
        if (c != ' ') h += c;
      if (h == "r_mm,z_mm") columns = 2;
      else if (h == "r_mm,z_upper_mm,z_lower_mm") columns = 3;
      else
        throw RunFileError(path + ": the first line must be the header r_mm,z_mm (or a run's "
                           "r_mm,z_upper_mm,z_lower_mm), found '" + line.substr(0, 80) + "'");
      return true;
    }
    const std::vector<std::string> cells = split_cells(line);
    std::vector<double> v(cells.size());
    bool numbers = cells.size() == columns;
    for (std::size_t c = 0; numbers && c < cells.size(); ++c)
      numbers = parse_number(cells[c], v[c]) && std::isfinite(v[c]);
    if (!numbers)
      throw RunFileError(path + ":" + std::to_string(line_no) + ": expected " + std::to_string(columns) +
                         " numbers (" + (columns == 2 ? "r_mm,z_mm" : "r_mm,z_upper_mm,z_lower_mm") +
                         ", finite), found '" + line.substr(0, 80) + "'");
    points.push_back({v[0] * 1e-3, v[1] * 1e-3});
    if (columns == 3) lower.push_back({v[0] * 1e-3, v[2] * 1e-3});
    return true;
  });
  if (columns == 0) throw RunFileError(path + " is empty (expected a header r_mm,z_mm and points)");
  points.insert(points.end(), lower.rbegin(), lower.rend());
  if (points.size() < 2) throw RunFileError(path + " has fewer than two points");
  return points;
}

std::vector<std::array<double, 2>> read_profile_csv(const std::string& path) {
  return parse_profile_csv(read_regular_file(path, kMaxTextFileBytes, "profile CSV"), path);
}

}  // namespace csph
