// VTK XML PolyData (.vtp) writer, one vertex per particle, and the ParaView collection (.pvd).
//
// Binary appended data (raw, little-endian, UInt64 headers): compact, fast, and read by
// ParaView and VTK's vtkXMLPolyDataReader. Points are (x, y, 0) = (r, z, 0) in axisymmetric
// runs. Every Snapshot field becomes a point-data array with its components named.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/snapshot.h"

namespace csph {

std::string vtp_document(const Snapshot& s);
void write_vtp(const std::string& path, const Snapshot& s);

// frames: (time, file relative to the .pvd's directory)
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& frames);

}  // namespace csph
