// Strict JSON access for scene files: every key read is recorded, every value read (or the
// default used in its place) is copied into a resolved document, and a key left unread is an
// error naming the file and the key path (pbrt-v4's ReportUnused, in spirit).
//
// Errors are thrown as SceneError with a message of the form
//   "<file>: <key.path[2].name>: expected <what>, got <value>".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/types.h"

namespace csph {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class JsonReader;

// Numeric bounds for a scene value, checked with a message that names the key.
struct Bounds {
  double min = -1e300, max = 1e300;
  bool min_open = false;  // min excluded (e.g. a length must be > 0)
  static Bounds positive(double max = 1e300) { return {0.0, max, true}; }
  static Bounds nonnegative(double max = 1e300) { return {0.0, max, false}; }
  static Bounds range(double lo, double hi) { return {lo, hi, false}; }
  static Bounds any() { return {}; }
};

class JsonNode {
 public:
  JsonNode(JsonReader* reader, const nlohmann::json* j, nlohmann::json::json_pointer ptr,
           std::string path);

  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  // True if the key is present with the value null (marks it read): lets `--set key=null`
  // remove an optional value, e.g. --set time.dt_s=null to switch to CFL steps.
  bool is_null(const std::string& key) const;
  bool is_object() const { return j_->is_object(); }
  bool is_array() const { return j_->is_array(); }
  std::size_t size() const { return j_->size(); }
  std::vector<std::string> keys() const;  // object keys, in file order (nlohmann sorts them)

  // Sub-objects and array elements; `at` requires the key, `child` may return nullopt.
  JsonNode at(const std::string& key, const char* expected = "an object") const;
  std::optional<JsonNode> child(const std::string& key) const;
  JsonNode operator[](std::size_t index) const;

  double number(const std::string& key, std::optional<double> def = std::nullopt,
                Bounds b = Bounds::any()) const;
  long integer(const std::string& key, std::optional<long> def, long min, long max) const;
  bool boolean(const std::string& key, std::optional<bool> def = std::nullopt) const;
  std::string string(const std::string& key, std::optional<std::string> def = std::nullopt,
                     const std::vector<std::string>& allowed = {}) const;
  Vec2 vec2(const std::string& key, std::optional<Vec2> def = std::nullopt,
            Bounds b = Bounds::any()) const;
  std::vector<std::string> strings(const std::string& key,
                                   std::optional<std::vector<std::string>> def) const;

  // Marks this whole subtree as read and returns it (for free-form blocks).
  const nlohmann::json& raw() const;

  [[noreturn]] void fail(const std::string& key, const std::string& expected,
                         const nlohmann::json* got) const;

 private:
  const nlohmann::json* get(const std::string& key) const;  // marks the key read
  void resolve(const std::string& key, const nlohmann::json& value) const;
  std::string sub(const std::string& key) const;

  JsonReader* r_;
  const nlohmann::json* j_;
  nlohmann::json::json_pointer ptr_;
  std::string path_;
};

class JsonReader {
 public:
  JsonReader(nlohmann::json doc, std::string file);

  JsonNode root();
  const std::string& file() const { return file_; }
  // Throws SceneError listing the keys no part of the program read.
  void check_all_read() const;
  const nlohmann::json& resolved() const { return resolved_; }

 private:
  friend class JsonNode;
  void walk_unread(const nlohmann::json& j, const nlohmann::json::json_pointer& ptr,
                   const std::string& path, std::vector<std::string>& out) const;

  nlohmann::json doc_;
  std::string file_;
  std::set<std::string> read_;  // JSON pointers of the keys read
  nlohmann::json resolved_ = nlohmann::json::object();
};

// Parses JSON text with a message naming the file, line and column on a syntax error.
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

// Applies `--set key.path=JSON` overrides (dotted keys, numeric indices into arrays).
void apply_override(nlohmann::json& doc, const std::string& assignment, const std::string& file);

}  // namespace csph
