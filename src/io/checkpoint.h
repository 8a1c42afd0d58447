// Checkpoint files: a versioned binary container of named records with a checksum.
//
// Layout (little-endian, as written by x86-64):
//   "CSPHCKPT"            8 bytes magic
//   u32 version           kCheckpointVersion
//   u32 byte-order mark   0x01020304
//   u32 record count
//   records, each: u32 name length, name bytes, u64 data length, data bytes
//   u64 checksum          FNV-1a 64 of every byte above it (magic included)
//   "CKPT_END"            8 bytes end mark
// A file that is short, has a bad mark, an unknown version or a checksum that does not match is
// refused with CheckpointError saying which; nothing of it is used.
//
// What goes in the records is the caller's business (Simulation::save_state, the run driver);
// arrays are stored as their raw bytes (trivially copyable element types only).
#pragma once

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/types.h"

namespace csph {

constexpr std::uint32_t kCheckpointVersion = 1;

// Element types stored as raw bytes: trivially copyable ones, and Eigen's fixed-size Vec2
// (two doubles in memory; Eigen declares a copy constructor, so the trait says no).
template <class T>
struct RawStorable : std::is_trivially_copyable<T> {};
template <>
struct RawStorable<Vec2> : std::true_type {};

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CheckpointData {
 public:
  void put(const std::string& name, std::string bytes) { records_[name] = std::move(bytes); }

  template <class T>
  void put_array(const std::string& name, const std::vector<T>& a) {
    static_assert(RawStorable<T>::value);
    put(name, std::string(reinterpret_cast<const char*>(a.data()), a.size() * sizeof(T)));
  }
  template <class T>
  void put_value(const std::string& name, const T& v) {
    static_assert(RawStorable<T>::value);
    put(name, std::string(reinterpret_cast<const char*>(&v), sizeof(T)));
  }

  bool has(const std::string& name) const { return records_.count(name) != 0; }
  // The record's bytes; CheckpointError if it is missing.
  const std::string& get(const std::string& name) const;

  // Fills `a` with `count` elements from the record; CheckpointError if its size differs.
  template <class T>
  void get_array(const std::string& name, std::vector<T>& a, std::size_t count) const {
    static_assert(RawStorable<T>::value);
    const std::string& b = get(name);
    if (b.size() != count * sizeof(T))
      throw CheckpointError("record '" + name + "' holds " + std::to_string(b.size()) +
                            " bytes, expected " + std::to_string(count * sizeof(T)));
    a.resize(count);
    if (count) std::memcpy(static_cast<void*>(a.data()), b.data(), b.size());
  }
  template <class T>
  T get_value(const std::string& name) const {
    static_assert(RawStorable<T>::value);
    const std::string& b = get(name);
    if (b.size() != sizeof(T))
      throw CheckpointError("record '" + name + "' holds " + std::to_string(b.size()) +
                            " bytes, expected " + std::to_string(sizeof(T)));
    T v;
    std::memcpy(&v, b.data(), sizeof(T));
    return v;
  }

  const std::map<std::string, std::string>& records() const { return records_; }

 private:
  std::map<std::string, std::string> records_;
};

// Serialises to the layout above.
std::string encode_checkpoint(const CheckpointData& d);
// Parses and verifies; throws CheckpointError (short file, bad marks, version, checksum).
CheckpointData decode_checkpoint(const std::string& bytes);

// Writes atomically (temporary name, fsync, rename). Throws IoError.
void write_checkpoint(const std::string& path, const CheckpointData& d);
// Reads and verifies `path`; throws CheckpointError naming the file and what is wrong.
CheckpointData read_checkpoint(const std::string& path);

std::uint64_t fnv1a64(const char* p, std::size_t n);

}  // namespace csph
