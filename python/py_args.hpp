#pragma once
// Reading arguments from Python (numbers, points, arrays) and making results (arrays, or
// lists without numpy), shared by the module's files. Every bad argument raises TypeError
// (not a number, not a sequence) or ValueError (a wrong shape), naming the argument.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "gaplan/geometry/vec2.hpp"

namespace gaplan::py_args {

namespace py = pybind11;

// True when numpy can be imported. Lists and tuples are read, and results made, without
// it: pybind11's array type throws ImportError on first use when numpy is missing.
inline bool haveNumpy() {
  try {
    py::module_::import("numpy");
    return true;
  } catch (py::error_already_set& e) {
    if (!e.matches(PyExc_ImportError)) throw;
    return false;
  }
}

inline bool isSequence(const py::handle& o) {
  return py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o);
}

inline double numberAt(const py::handle& v, const std::string& what) {
  if (!py::isinstance<py::int_>(v) && !py::isinstance<py::float_>(v) && !PyNumber_Check(v.ptr()))
    throw py::type_error(what + ": must be a number");
  return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
}

// Reads an (n, 2) array, a list of [x, y] rows, or an empty sequence of numbers.
inline std::vector<Vec2> points(const py::object& o, const char* what) {
  std::vector<Vec2> out;
  if (o.is_none()) return out;
  if (isSequence(o)) {
    for (const auto& row : o) {
      const auto at = std::string(what) + "[" + std::to_string(out.size()) + "]";
      // A flat list or a row of another length: the same message as for an array.
      if (!py::isinstance<py::sequence>(row) || py::isinstance<py::str>(row) ||
          py::reinterpret_borrow<py::sequence>(row).size() != 2)
        throw py::value_error(std::string(what) + ": must have shape (n, 2)");
      const auto r = py::reinterpret_borrow<py::sequence>(row);
      out.push_back({numberAt(r[0], at), numberAt(r[1], at)});
    }
    return out;
  }
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
  if (!a) throw py::type_error(std::string(what) + ": must be an array of [x, y] rows");
  if (a.size() == 0) return out;
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error(std::string(what) + ": must have shape (n, 2)");
  const auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) out.push_back({r(i, 0), r(i, 1)});
  return out;
}

// Reads n numbers: a sequence or a 1-D array (a str is not a sequence of numbers here).
inline std::vector<double> numbers(const py::object& o, const std::string& what) {
  std::vector<double> out;
  if (isSequence(o)) {
    out.reserve(py::len(o));
    for (const auto& v : o)
      out.push_back(numberAt(v, what + "[" + std::to_string(out.size()) + "]"));
    return out;
  }
  if (py::isinstance<py::str>(o) || py::isinstance<py::bytes>(o) || !haveNumpy())
    throw py::type_error(what + ": must be a sequence of numbers");
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(o);
  if (!a) throw py::type_error(what + ": must be a sequence of numbers");
  if (a.ndim() != 1) throw py::value_error(what + ": must be one-dimensional");
  out.assign(a.data(), a.data() + a.size());
  return out;
}

// Reads [x, y]: two numbers in a sequence or an array.
inline Vec2 point(const py::object& o, const char* what) {
  if (py::isinstance<py::str>(o) || py::isinstance<py::bytes>(o) ||
      !py::isinstance<py::sequence>(o))
    throw py::type_error(std::string(what) + ": must be [x, y]");
  const auto s = py::reinterpret_borrow<py::sequence>(o);
  if (s.size() != 2) throw py::value_error(std::string(what) + ": must be [x, y]");
  return {numberAt(s[0], what), numberAt(s[1], what)};
}

// Points as a (k, 2) float64 array, or a list of (x, y) tuples without numpy.
inline py::object pointsOut(const std::vector<Vec2>& pts) {
  if (haveNumpy()) {
    py::array_t<double> a({static_cast<py::ssize_t>(pts.size()), static_cast<py::ssize_t>(2)});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      w(static_cast<py::ssize_t>(i), 0) = pts[i].x;
      w(static_cast<py::ssize_t>(i), 1) = pts[i].y;
    }
    return a;
  }
  py::list l;
  for (const auto& q : pts) l.append(py::make_tuple(q.x, q.y));
  return l;
}

// Numbers as a (k,) array of T, or a list without numpy.
template <class T>
py::object numbersOut(const std::vector<T>& v) {
  if (haveNumpy()) {
    py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  }
  py::list l;
  for (const T& x : v) l.append(x);
  return l;
}

}  // namespace gaplan::py_args
