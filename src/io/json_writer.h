// A tiny JSON writer: objects keep their keys in insertion order, so the
// output is deterministic; numbers are printed with "%.17g" (they read back
// bit-exact) and non-finite numbers as null. Objects and arrays are built
// value by value and nested by copy, e.g. the CLI adds its own keys to the
// quality report's object.
#pragma once
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace tetfront::io {

namespace json_detail {

inline std::string number(double value) {
  if (!std::isfinite(value)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

template <class Int>
std::string integer(Int value) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

inline std::string quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escape[8];
          std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
          out += escape;
        } else {
          out += c;  // UTF-8 passes through unchanged
        }
    }
  }
  return out + "\"";
}

// Indents a rendered value that is nested one level deeper. Rendered strings
// hold no raw newline (they are escaped), so every newline is structure.
inline std::string indented(const std::string& rendered) {
  std::string out;
  out.reserve(rendered.size() + rendered.size() / 8);
  for (const char c : rendered) {
    out += c;
    if (c == '\n') out += "  ";
  }
  return out;
}

template <class T>
constexpr bool is_integer_v = std::is_integral_v<T> && !std::is_same_v<T, bool>;

}  // namespace json_detail

class JsonObject;

// A JSON array; values are rendered when pushed.
class JsonArray {
 public:
  JsonArray& push(double value) { return push_rendered(json_detail::number(value)); }
  template <class Int, std::enable_if_t<json_detail::is_integer_v<Int>, int> = 0>
  JsonArray& push(Int value) {
    return push_rendered(json_detail::integer(value));
  }
  JsonArray& push(bool value) { return push_rendered(value ? "true" : "false"); }
  JsonArray& push(const char* value) { return push(std::string_view(value)); }
  JsonArray& push(std::string_view value) { return push_rendered(json_detail::quoted(value)); }
  inline JsonArray& push(const JsonObject& value);
  JsonArray& push(const JsonArray& value) { return push_rendered(value.str()); }

  std::size_t size() const { return items_.size(); }

  // Pretty-printed with two-space indentation; "[]" when empty.
  std::string str() const {
    if (items_.empty()) return "[]";
    std::string out = "[";
    for (std::size_t i = 0; i < items_.size(); ++i) {
      out += i == 0 ? "\n  " : ",\n  ";
      out += json_detail::indented(items_[i]);
    }
    return out + "\n]";
  }

 private:
  JsonArray& push_rendered(std::string rendered) {
    items_.push_back(std::move(rendered));
    return *this;
  }
  std::vector<std::string> items_;
};

// A JSON object; keys keep their insertion order. Adding a key twice is a
// programming error and throws std::logic_error.
class JsonObject {
 public:
  JsonObject& add(std::string_view key, double value) {
    return add_rendered(key, json_detail::number(value));
  }
  template <class Int, std::enable_if_t<json_detail::is_integer_v<Int>, int> = 0>
  JsonObject& add(std::string_view key, Int value) {
    return add_rendered(key, json_detail::integer(value));
  }
  JsonObject& add(std::string_view key, bool value) {
    return add_rendered(key, value ? "true" : "false");
  }
  // Without this overload a string literal would convert to bool.
  JsonObject& add(std::string_view key, const char* value) {
    return add(key, std::string_view(value));
  }
  JsonObject& add(std::string_view key, std::string_view value) {
    return add_rendered(key, json_detail::quoted(value));
  }
  JsonObject& add(std::string_view key, const JsonObject& value) {
    return add_rendered(key, value.str());
  }
  JsonObject& add(std::string_view key, const JsonArray& value) {
    return add_rendered(key, value.str());
  }

  // Appends every member of `other`, in its order.
  JsonObject& merge(const JsonObject& other) {
    for (const auto& [key, rendered] : other.members_) add_rendered(key, rendered);
    return *this;
  }

  bool contains(std::string_view key) const {
    for (const auto& member : members_)
      if (member.first == key) return true;
    return false;
  }
  std::size_t size() const { return members_.size(); }

  // Pretty-printed with two-space indentation; "{}" when empty.
  std::string str() const {
    if (members_.empty()) return "{}";
    std::string out = "{";
    for (std::size_t i = 0; i < members_.size(); ++i) {
      out += i == 0 ? "\n  " : ",\n  ";
      out += json_detail::quoted(members_[i].first);
      out += ": ";
      out += json_detail::indented(members_[i].second);
    }
    return out + "\n}";
  }

 private:
  JsonObject& add_rendered(std::string_view key, std::string rendered) {
    if (contains(key)) throw std::logic_error("JsonObject: duplicate key " + std::string(key));
    members_.emplace_back(std::string(key), std::move(rendered));
    return *this;
  }
  std::vector<std::pair<std::string, std::string>> members_;  // key, rendered value
};

inline JsonArray& JsonArray::push(const JsonObject& value) { return push_rendered(value.str()); }

}  // namespace tetfront::io
