// Safe file output: every file is written to a temporary name in its directory and renamed into
// place, so a crash never leaves a half-written file. Errors (full disk, no permission) throw
// IoError naming the file.
#pragma once

#include <cstddef>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace csph {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void write_file_atomic(const std::string& path, const std::string& content);

// The same for a file written in pieces: the pieces go to a temporary file beside `path`
// (`tmp`, or path + ".tmp.<pid>"); commit() flushes it (to the disk too when `sync`) and renames
// it into place. Destroyed uncommitted (an error on the way), it removes the temporary file and
// leaves `path` as it was. Throws IoError.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path, bool sync = true, std::string tmp = {});
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(const void* data, std::size_t size);
  void commit();

 private:
  [[noreturn]] void fail(const char* what, int err);
  std::string path_, tmp_;
  bool sync_;
  std::FILE* f_ = nullptr;
};

// Peak resident memory of this process (VmHWM), kB.
long peak_memory_kb();

// The memory guard: 80 % of this machine's physical memory, bytes. Nothing read from a file
// (a scene's particle count, a frame's point count, a checkpoint) may claim more.
double memory_guard_bytes();

// Number formatting with full double precision (17 significant digits).
std::string fmt17(double v);
// A CSV cell (RFC 4180): as it is, or in double quotes with "" for a quote when it holds a
// comma, a quote or a line end (read back by run_files.h's parse_text_csv).
std::string csv_cell(const std::string& s);

}  // namespace csph
