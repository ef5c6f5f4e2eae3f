#include "gaplan/planning/params.hpp"

#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace gaplan {

ParamValue parseParamValue(std::string_view v) {
  if (v == "true") return true;
  if (v == "false") return false;
  double d = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  if (!v.empty() && ec == std::errc() && end == v.data() + v.size()) return d;
  return std::string(v);
}

std::string parseParamAssignment(std::string_view text, std::string origin, Param& out) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) return "expected key=value";
  out.key = std::string(text.substr(0, eq));
  out.value = parseParamValue(text.substr(eq + 1));
  out.origin = std::move(origin);
  return {};
}

std::string rangeText(const ParamInfo& info) {
  switch (info.kind) {
    case ParamKind::kBool:
      return "true or false";
    case ParamKind::kChoice: {
      std::string s;
      for (std::size_t i = 0; i < info.choices.size(); ++i)
        s += fmt::format("{}\"{}\"", i == 0 ? "" : (i + 1 == info.choices.size() ? " or " : ", "),
                         info.choices[i]);
      return s;
    }
    default:
      return fmt::format("{}{}, {}]", info.lo_open ? "(" : "[", info.lo, info.hi);
  }
}

std::string valueText(const ParamValue& v) {
  if (const double* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return fmt::format("\"{}\"", std::get<std::string>(v));
}

namespace detail {

std::string checkValue(const ParamInfo& info, const ParamValue& v) {
  switch (info.kind) {
    case ParamKind::kBool:
      return std::holds_alternative<bool>(v) ? "" : "must be true or false";
    case ParamKind::kChoice: {
      const auto* s = std::get_if<std::string>(&v);
      if (s)
        for (const auto c : info.choices)
          if (c == *s) return {};
      return fmt::format("must be {}", rangeText(info));
    }
    case ParamKind::kInt: {
      const double* d = std::get_if<double>(&v);
      if (!d || !std::isfinite(*d) || std::floor(*d) != *d) return "must be an integer";
      break;
    }
    case ParamKind::kNumber:
      if (!std::holds_alternative<double>(v)) return "must be a number";
      break;
  }
  const double d = std::get<double>(v);
  const bool below = info.lo_open ? !(d > info.lo) : !(d >= info.lo);
  if (!std::isfinite(d) || below || d > info.hi)
    return fmt::format("must be in {} (got {})", rangeText(info), d);
  return {};
}

std::string where(const Param& p) { return p.origin.empty() ? p.key : p.origin; }

std::string unknownKey(const Param& p, std::string_view planner, std::span<const ParamInfo> known) {
  if (known.empty())
    return fmt::format("{}: unknown parameter (planner {} has none)", where(p), planner);
  std::string names;
  for (const auto& k : known) names += fmt::format("{}{}", names.empty() ? "" : ", ", k.key);
  return fmt::format("{}: unknown parameter of planner {} (known: {})", where(p), planner, names);
}

}  // namespace detail
}  // namespace gaplan
