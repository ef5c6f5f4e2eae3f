#pragma once
// Planner parameters, declared once. A planner lists its parameters in one table
// (key, field, range, unit, one line of doc; OMPL's declared parameters are the
// model); applying named values (a scenario's "params", --param), validating a
// struct, `gaplan planners --params` and the tables in docs/api.md all come from
// that table, so a range is written in one place only.

#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <fmt/format.h>

namespace gaplan {

using ParamValue = std::variant<double, bool, std::string>;

struct Param {
  Param() = default;
  Param(std::string k, ParamValue v, std::string o = {})
      : key(std::move(k)), value(std::move(v)), origin(std::move(o)) {}

  std::string key;
  ParamValue value;
  // Where the value came from, for messages: "s.json: /planner/params/population",
  // "--param population=2". Empty: messages start with the key.
  std::string origin;
};

using ParamSet = std::vector<Param>;

enum class ParamKind { kInt, kNumber, kBool, kChoice };

// What a table says of one parameter, without the struct it belongs to.
struct ParamInfo {
  std::string_view key;
  ParamKind kind = ParamKind::kNumber;
  double lo = 0.0, hi = 0.0;                  // kInt, kNumber: the range, inclusive
  bool lo_open = false;                       // kNumber: (lo, hi] instead of [lo, hi]
  std::span<const std::string_view> choices;  // kChoice
  std::string_view unit;                      // "" when unitless
  std::string_view doc;                       // one line: meaning, and effect on run time
};

// A value as a command line writes it: true, false, a decimal number (no hex, no
// leading '+' or spaces), else text.
ParamValue parseParamValue(std::string_view text);
// "key=value" into `out` with `origin` for its messages: "" or what is wrong.
std::string parseParamAssignment(std::string_view text, std::string origin, Param& out);

// "[4, 1000]", "(0, 100]", "true or false", "\"paper\" or \"spacetime\"".
std::string rangeText(const ParamInfo& info);
// A value as the tables and messages write it.
std::string valueText(const ParamValue& v);

// One parameter of the struct P: its info and how to reach its field.
template <class P>
struct ParamDecl {
  ParamInfo info;
  int& (*as_int)(P&) = nullptr;
  double& (*as_number)(P&) = nullptr;
  bool& (*as_bool)(P&) = nullptr;
  // kChoice: the index into info.choices of the field's value, and the setter.
  int (*get_choice)(const P&) = nullptr;
  void (*set_choice)(P&, int) = nullptr;

  ParamValue get(const P& p) const {
    P& q = const_cast<P&>(p);  // the accessors only read here
    switch (info.kind) {
      case ParamKind::kInt:
        return static_cast<double>(as_int(q));
      case ParamKind::kNumber:
        return as_number(q);
      case ParamKind::kBool:
        return as_bool(q);
      case ParamKind::kChoice:
        return std::string(info.choices[static_cast<std::size_t>(get_choice(p))]);
    }
    return 0.0;
  }
};

template <class P>
using ParamTable = std::vector<ParamDecl<P>>;

// The info column of a table (for listings and docs).
template <class P>
std::vector<ParamInfo> paramInfos(const ParamTable<P>& table) {
  std::vector<ParamInfo> out;
  for (const auto& d : table) out.push_back(d.info);
  return out;
}

namespace detail {
// "" when v fits info, else "must be ..." (with the value got).
std::string checkValue(const ParamInfo& info, const ParamValue& v);
std::string where(const Param& p);
std::string unknownKey(const Param& p, std::string_view planner, std::span<const ParamInfo> known);
}  // namespace detail

// Applies named values to `p`: "" or "ORIGIN: what is wrong" (ORIGIN is the param's
// origin, or its key). Unknown keys are errors; a bad value leaves p unchanged.
template <class P>
std::string applyParams(const ParamTable<P>& table, const ParamSet& set, P& p,
                        std::string_view planner) {
  for (const Param& q : set) {
    const ParamDecl<P>* d = nullptr;
    for (const auto& t : table)
      if (t.info.key == q.key) d = &t;
    if (!d) {
      const auto infos = paramInfos(table);
      return detail::unknownKey(q, planner, infos);
    }
    if (auto e = detail::checkValue(d->info, q.value); !e.empty())
      return detail::where(q) + ": " + e;
    switch (d->info.kind) {
      case ParamKind::kInt:
        d->as_int(p) = static_cast<int>(std::get<double>(q.value));
        break;
      case ParamKind::kNumber:
        d->as_number(p) = std::get<double>(q.value);
        break;
      case ParamKind::kBool:
        d->as_bool(p) = std::get<bool>(q.value);
        break;
      case ParamKind::kChoice: {
        const auto& s = std::get<std::string>(q.value);
        for (std::size_t i = 0; i < d->info.choices.size(); ++i)
          if (d->info.choices[i] == s) d->set_choice(p, static_cast<int>(i));
        break;
      }
    }
  }
  return {};
}

// Every field of `p` against its declared range: "" or "key: must be ... (got v)".
template <class P>
std::string validateParams(const ParamTable<P>& table, const P& p) {
  for (const auto& d : table)
    if (auto e = detail::checkValue(d.info, d.get(p)); !e.empty())
      return fmt::format("{}: {}", d.info.key, e);
  return {};
}

// Table rows, kept short: each declares a field by a lambda that returns it.
template <class P>
ParamDecl<P> intParam(std::string_view key, int& (*f)(P&), int lo, int hi, std::string_view unit,
                      std::string_view doc) {
  ParamDecl<P> d;
  d.info = {key, ParamKind::kInt, double(lo), double(hi), false, {}, unit, doc};
  d.as_int = f;
  return d;
}
template <class P>
ParamDecl<P> numberParam(std::string_view key, double& (*f)(P&), double lo, double hi,
                         std::string_view unit, std::string_view doc, bool lo_open = false) {
  ParamDecl<P> d;
  d.info = {key, ParamKind::kNumber, lo, hi, lo_open, {}, unit, doc};
  d.as_number = f;
  return d;
}
template <class P>
ParamDecl<P> boolParam(std::string_view key, bool& (*f)(P&), std::string_view doc) {
  ParamDecl<P> d;
  d.info = {key, ParamKind::kBool, 0, 0, false, {}, "", doc};
  d.as_bool = f;
  return d;
}
template <class P>
ParamDecl<P> choiceParam(std::string_view key, std::span<const std::string_view> choices,
                         int (*get)(const P&), void (*set)(P&, int), std::string_view doc) {
  ParamDecl<P> d;
  d.info = {key, ParamKind::kChoice, 0, 0, false, choices, "", doc};
  d.get_choice = get;
  d.set_choice = set;
  return d;
}

}  // namespace gaplan
