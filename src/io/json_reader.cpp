// Strict JSON reading for scene files (see json_reader.h).
#include "io/json_reader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace csph {

using nlohmann::json;

namespace {

std::string show(const json* j) {
  if (!j) return "nothing (the key is missing)";
  std::string s = j->dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  const char* kind = j->is_object()   ? "an object "
                     : j->is_array()  ? "an array "
                     : j->is_string() ? "a string "
                     : j->is_boolean() ? "a boolean "
                     : j->is_null()   ? ""
                                      : "";
  return std::string(kind) + s;
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

}  // namespace

JsonNode::JsonNode(JsonReader* reader, const json* j, json::json_pointer ptr, std::string path)
    : r_(reader), j_(j), ptr_(std::move(ptr)), path_(std::move(path)) {}

std::string JsonNode::sub(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void JsonNode::fail(const std::string& key, const std::string& expected, const json* got) const {
  const std::string where = key.empty() ? (path_.empty() ? "(top level)" : path_) : sub(key);
  if (!got && !key.empty() && j_->is_object()) {
    const auto it = j_->find(key);
    if (it != j_->end()) got = &*it;  // show the value that was refused
  }
  throw SceneError(r_->file_ + ": " + where + ": expected " + expected + ", got " + show(got));
}

bool JsonNode::has(const std::string& key) const {
  return j_->is_object() && j_->contains(key);
}

bool JsonNode::is_null(const std::string& key) const {
  const json* j = has(key) ? get(key) : nullptr;
  return j && j->is_null();
}

std::vector<std::string> JsonNode::keys() const {
  std::vector<std::string> out;
  if (j_->is_object())
    for (auto it = j_->begin(); it != j_->end(); ++it) out.push_back(it.key());
  return out;
}

const json* JsonNode::get(const std::string& key) const {
  if (!j_->is_object()) fail("", "an object", j_);
  auto it = j_->find(key);
  if (it == j_->end()) return nullptr;
  r_->read_.insert((ptr_ / key).to_string());
  return &*it;
}

void JsonNode::resolve(const std::string& key, const json& value) const {
  r_->resolved_[ptr_ / key] = value;
}

JsonNode JsonNode::at(const std::string& key, const char* expected) const {
  const json* j = get(key);
  if (!j) fail(key, expected, nullptr);
  if (std::string(expected) == "an object" && !j->is_object()) fail(key, expected, j);
  if (std::string(expected) == "an array" && !j->is_array()) fail(key, expected, j);
  if (j->is_object() && !r_->resolved_.contains(ptr_ / key)) resolve(key, json::object());
  if (j->is_array() && !r_->resolved_.contains(ptr_ / key)) resolve(key, json::array());
  return JsonNode(r_, j, ptr_ / key, sub(key));
}

std::optional<JsonNode> JsonNode::child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return at(key, "a value");
}

JsonNode JsonNode::operator[](std::size_t index) const {
  if (!j_->is_array() || index >= j_->size()) fail("", "an array of more elements", j_);
  const json* e = &(*j_)[index];
  auto p = ptr_ / index;
  if (e->is_object() && !r_->resolved_.contains(p)) r_->resolved_[p] = json::object();
  return JsonNode(r_, e, p, path_ + "[" + std::to_string(index) + "]");
}

double JsonNode::number(const std::string& key, std::optional<double> def, Bounds b) const {
  const json* j = get(key);
  double v;
  if (!j) {
    if (!def) fail(key, "a number", nullptr);
    v = *def;
  } else {
    if (!j->is_number()) fail(key, "a number", j);
    v = j->get<double>();
  }
  if (!std::isfinite(v)) fail(key, "a finite number", j);
  const bool low = b.min_open ? v <= b.min : v < b.min;
  if (low || v > b.max) {
    std::string range;
    if (b.max >= 1e299)
      range = b.min_open ? "a number > " + fmt(b.min) : "a number >= " + fmt(b.min);
    else
      range = "a number in " + std::string(b.min_open ? "(" : "[") + fmt(b.min) + ", " +
              fmt(b.max) + "]";
    fail(key, range, j);
  }
  resolve(key, v);
  return v;
}

long JsonNode::integer(const std::string& key, std::optional<long> def, long min,
                       long max) const {
  const json* j = get(key);
  long v;
  if (!j) {
    if (!def) fail(key, "an integer", nullptr);
    v = *def;
  } else {
    if (!j->is_number_integer()) fail(key, "an integer", j);
    v = j->get<long>();
  }
  if (v < min || v > max)
    fail(key, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", j);
  resolve(key, v);
  return v;
}

bool JsonNode::boolean(const std::string& key, std::optional<bool> def) const {
  const json* j = get(key);
  bool v;
  if (!j) {
    if (!def) fail(key, "true or false", nullptr);
    v = *def;
  } else {
    if (!j->is_boolean()) fail(key, "true or false", j);
    v = j->get<bool>();
  }
  resolve(key, v);
  return v;
}

std::string JsonNode::string(const std::string& key, std::optional<std::string> def,
                             const std::vector<std::string>& allowed) const {
  const json* j = get(key);
  std::string v;
  std::string expected = "a string";
  if (!allowed.empty()) {
    expected = "one of";
    for (std::size_t k = 0; k < allowed.size(); ++k)
      expected += (k ? ", \"" : " \"") + allowed[k] + "\"";
  }
  if (!j) {
    if (!def) fail(key, expected, nullptr);
    v = *def;
  } else {
    if (!j->is_string()) fail(key, expected, j);
    v = j->get<std::string>();
  }
  if (!allowed.empty()) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == v;
    if (!ok) fail(key, expected, j);
  }
  resolve(key, v);
  return v;
}

Vec2 JsonNode::vec2(const std::string& key, std::optional<Vec2> def, Bounds b) const {
  const json* j = get(key);
  Vec2 v;
  if (!j) {
    if (!def) fail(key, "an array of two numbers", nullptr);
    v = *def;
  } else {
    if (!j->is_array() || j->size() != 2 || !(*j)[0].is_number() || !(*j)[1].is_number())
      fail(key, "an array of two numbers", j);
    v = Vec2((*j)[0].get<double>(), (*j)[1].get<double>());
  }
  for (int c = 0; c < 2; ++c) {
    if (!std::isfinite(v[c]) || v[c] < b.min || v[c] > b.max)
      fail(key, "two finite numbers within bounds", j);
  }
  resolve(key, json::array({v[0], v[1]}));
  return v;
}

std::vector<std::string> JsonNode::strings(const std::string& key,
                                           std::optional<std::vector<std::string>> def) const {
  const json* j = get(key);
  std::vector<std::string> v;
  if (!j) {
    if (!def) fail(key, "an array of strings", nullptr);
    v = *def;
  } else {
    if (!j->is_array()) fail(key, "an array of strings", j);
    for (const auto& e : *j) {
      if (!e.is_string()) fail(key, "an array of strings", j);
      v.push_back(e.get<std::string>());
    }
  }
  r_->resolved_[ptr_ / key] = v;
  return v;
}

const json& JsonNode::raw() const {
  // Mark every key of the subtree as read.
  std::vector<std::pair<const json*, json::json_pointer>> stack{{j_, ptr_}};
  while (!stack.empty()) {
    auto [j, p] = stack.back();
    stack.pop_back();
    if (j->is_object())
      for (auto it = j->begin(); it != j->end(); ++it) {
        r_->read_.insert((p / it.key()).to_string());
        stack.push_back({&*it, p / it.key()});
      }
  }
  r_->resolved_[ptr_] = *j_;
  return *j_;
}

JsonReader::JsonReader(json doc, std::string file) : doc_(std::move(doc)), file_(std::move(file)) {
  if (!doc_.is_object())
    throw SceneError(file_ + ": (top level): expected an object, got " + show(&doc_));
}

JsonNode JsonReader::root() { return JsonNode(this, &doc_, json::json_pointer(), ""); }

void JsonReader::walk_unread(const json& j, const json::json_pointer& ptr, const std::string& path,
                             std::vector<std::string>& out) const {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const auto p = ptr / it.key();
      const std::string sp = path.empty() ? it.key() : path + "." + it.key();
      if (!read_.count(p.to_string()))
        out.push_back(sp);
      else
        walk_unread(*it, p, sp, out);
    }
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      walk_unread(j[k], ptr / k, path + "[" + std::to_string(k) + "]", out);
  }
}

void JsonReader::check_all_read() const {
  std::vector<std::string> unread;
  walk_unread(doc_, json::json_pointer(), "", unread);
  if (unread.empty()) return;
  std::string msg = file_ + ": " + unread[0] + ": expected a known key, got an unknown key";
  if (unread.size() > 1) {
    msg += " (also unknown:";
    for (std::size_t k = 1; k < unread.size() && k < 8; ++k) msg += " " + unread[k];
    if (unread.size() > 8) msg += " …";
    msg += ")";
  }
  msg += "; see docs/scene.md for the keys a scene may have";
  throw SceneError(msg);
}

namespace {

// The line and column (1-based) of byte `at` of `text`.
std::string line_col(const std::string& text, std::size_t at) {
  std::size_t line = 1, col = 1;
  for (std::size_t k = 0; k < std::min(at, text.size()); ++k) {
    if (text[k] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

// A scene is a few levels deep; a hostile file nested a million levels deep would exhaust the
// stack of the recursive steps after parsing (printing, walking). Refused before parsing.
constexpr int kMaxJsonDepth = 64;

void check_nesting(const std::string& text, const std::string& file) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (in_string) {
      if (c == '\\') ++k;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw SceneError(file + ":" + line_col(text, k) + ": expected JSON nested at most " +
                         std::to_string(kMaxJsonDepth) + " levels deep, got deeper");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& file) {
  check_nesting(text, file);
  try {
    return json::parse(text, nullptr, true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    // e.byte is 1-based: the error is at the byte before it
    throw SceneError(file + ":" + line_col(text, e.byte > 0 ? e.byte - 1 : 0) +
                     ": expected valid JSON, got a " + what);
  } catch (const json::exception& e) {
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    throw SceneError(file + ": expected valid JSON with finite numbers, got a " + what);
  }
}

void apply_override(json& doc, const std::string& assignment, const std::string& file) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(file + ": --set " + assignment + ": expected KEY=VALUE, got no '='");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::parse_error&) {
    throw SceneError(file + ": --set " + key + ": expected a JSON value (strings in quotes, e.g. " +
                     key + "='\"name\"'), got " + text);
  }
  json* cur = &doc;
  std::size_t start = 0;
  std::string done;
  while (true) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (part.empty()) throw SceneError(file + ": --set " + key + ": expected a dotted key path");
    const bool last = dot == std::string::npos;
    done += (done.empty() ? "" : ".") + part;
    if (cur->is_array()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(part);
      } catch (...) {
        throw SceneError(file + ": --set " + done + ": expected an array index, got " + part);
      }
      if (idx >= cur->size())
        throw SceneError(file + ": --set " + done + ": expected an index below " +
                         std::to_string(cur->size()) + ", got " + part);
      cur = &(*cur)[idx];
    } else if (cur->is_object()) {
      if (!cur->contains(part)) {
        // Create a leaf (or an intermediate object): the strict key check then rejects any
        // name the program does not know, so a typo in --set is still caught.
        (*cur)[part] = last ? json() : json::object();
      }
      cur = &(*cur)[part];
    } else {
      throw SceneError(file + ": --set " + done + ": expected an object or array to set into, got " +
                       cur->dump());
    }
    if (last) break;
    start = dot + 1;
  }
  *cur = value;
}

}  // namespace csph
