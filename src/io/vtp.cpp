// .vtp and .pvd writers (see vtp.h).
#include "io/vtp.h"

#include <cstdint>
#include <cstring>
#include <sstream>

#include "io/files.h"

namespace csph {

namespace {

template <class T>
void append_block(std::string& blob, const std::vector<T>& data) {
  const std::uint64_t bytes = data.size() * sizeof(T);
  blob.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  blob.append(reinterpret_cast<const char*>(data.data()), bytes);
}

}  // namespace

std::string vtp_document(const Snapshot& s) {
  const std::size_t n = s.size();
  std::ostringstream xml;
  std::string blob;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <PolyData>\n"
      << "    <FieldData>\n"
      << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
      << fmt17(s.time_s) << "</DataArray>\n"
      << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
      << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  auto array_tag = [&](const char* type, const std::string& name, int comps,
                       const std::vector<std::string>& cnames) {
    xml << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
    if (comps > 1) xml << " NumberOfComponents=\"" << comps << "\"";
    for (std::size_t c = 0; c < cnames.size(); ++c)
      xml << " ComponentName" << c << "=\"" << cnames[c] << "\"";
    xml << " format=\"appended\" offset=\"" << blob.size() << "\"/>\n";
  };
  // Points
  xml << "      <Points>\n";
  array_tag("Float64", "Points", 3, {});
  {
    std::vector<double> pts(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      pts[3 * i] = s.x[i];
      pts[3 * i + 1] = s.y[i];
      pts[3 * i + 2] = 0.0;
    }
    append_block(blob, pts);
  }
  xml << "      </Points>\n";
  // Point data
  xml << "      <PointData>\n";
  array_tag("Int32", "body", 1, {});
  append_block(blob, std::vector<std::int32_t>(s.body.begin(), s.body.end()));
  array_tag("Float64", "spacing", 1, {});
  append_block(blob, s.spacing);
  for (const auto& f : s.fields) {
    array_tag("Float64", f.name, f.components, f.component_names);
    append_block(blob, f.data);
  }
  xml << "      </PointData>\n";
  // One vertex cell per particle, so ParaView shows points without a glyph filter.
  xml << "      <Verts>\n";
  array_tag("Int64", "connectivity", 1, {});
  {
    std::vector<std::int64_t> conn(n), offs(n);
    for (std::size_t i = 0; i < n; ++i) {
      conn[i] = std::int64_t(i);
      offs[i] = std::int64_t(i + 1);
    }
    append_block(blob, conn);
    xml << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\""
        << blob.size() << "\"/>\n";
    append_block(blob, offs);
  }
  xml << "      </Verts>\n"
      << "    </Piece>\n"
      << "  </PolyData>\n"
      << "  <AppendedData encoding=\"raw\">\n   _";
  std::string out = xml.str();
  out += blob;
  out += "\n  </AppendedData>\n</VTKFile>\n";
  return out;
}

void write_vtp(const std::string& path, const Snapshot& s) { write_file_atomic(path, vtp_document(s)); }

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <Collection>\n";
  for (const auto& [t, file] : frames)
    o << "    <DataSet timestep=\"" << fmt17(t) << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  o << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path, o.str());
}

}  // namespace csph
