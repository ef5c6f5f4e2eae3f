#pragma once
// What the JSON readers of io share (private to io): a bad value as pointer +
// message, the names of JSON types in messages, and nlohmann's exception texts
// cleaned for quoting.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gaplan::io_detail {

// Thrown inside a reader, caught at its entry point: "FILE: POINTER: MESSAGE".
struct Bad {
  std::string pointer;
  std::string message;
};

[[noreturn]] inline void fail(const std::string& ptr, const std::string& msg) {
  throw Bad{ptr.empty() ? "/" : ptr, msg};
}

// "a string", "an array", ...; with `fractions`, a non-integral number is "a fraction".
inline std::string typeName(const nlohmann::json& j, bool fractions = false) {
  using t = nlohmann::json::value_t;
  switch (j.type()) {
    case t::null:
      return "null";
    case t::boolean:
      return "a boolean";
    case t::string:
      return "a string";
    case t::array:
      return "an array";
    case t::object:
      return "an object";
    case t::binary:
      return "binary";
    case t::discarded:
      return "nothing";
    case t::number_float:
      return fractions ? "a fraction" : "a number";
    default:
      return "a number";
  }
}

// nlohmann's texts read "[json.exception.parse_error.101] parse error at line 1,
// column 2: ..."; messages quote what follows the bracket.
inline std::string jsonReason(std::string_view what) {
  const auto pos = what.find("] ");
  return std::string(pos == std::string_view::npos ? what : what.substr(pos + 2));
}

}  // namespace gaplan::io_detail
