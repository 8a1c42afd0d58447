// Atomic file writes (see files.h).
#include "io/files.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace csph {

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.write(content.data(), content.size());
  f.commit();
}

AtomicFile::AtomicFile(std::string path, bool sync, std::string tmp)
    : path_(std::move(path)), tmp_(tmp.empty() ? path_ + ".tmp." + std::to_string(getpid()) : std::move(tmp)),
      sync_(sync) {
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (!f_) throw IoError(path_ + ": cannot write (" + std::strerror(errno) + ")");
}

AtomicFile::~AtomicFile() {
  if (!f_) return;
  std::fclose(f_);
  std::remove(tmp_.c_str());
}

void AtomicFile::fail(const char* what, int err) {
  if (f_) std::fclose(f_);
  f_ = nullptr;
  std::remove(tmp_.c_str());
  throw IoError(path_ + ": " + what + " (" + std::strerror(err ? err : EIO) + ")");
}

void AtomicFile::write(const void* data, std::size_t size) {
  if (!f_) throw IoError(path_ + ": written after it was committed");
  errno = 0;
  if (size > 0 && std::fwrite(data, 1, size, f_) != size) fail("cannot write", errno);
}

void AtomicFile::commit() {
  if (!f_) throw IoError(path_ + ": committed twice");
  errno = 0;
  if (std::fflush(f_) != 0 || (sync_ && fsync(fileno(f_)) != 0)) fail("cannot write", errno);
  const int closed = std::fclose(f_);
  f_ = nullptr;
  if (closed != 0) {
    const int e = errno;
    std::remove(tmp_.c_str());
    throw IoError(path_ + ": cannot write (" + std::strerror(e ? e : EIO) + ")");
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp_.c_str());
    throw IoError(path_ + ": cannot rename into place (" + std::strerror(e) + ")");
  }
}

long peak_memory_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

double memory_guard_bytes() {
  return 0.8 * double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string fmt17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace csph
