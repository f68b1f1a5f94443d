// Shared pieces of the Python bindings (module `gaitcont`, extension `gaitcont._gaitcont`).
//
// The bindings hold no numerics: every function builds the library's Options from keyword
// arguments named as the command line's options (apps/gaitcont/*.cc), makes one library call
// and converts the returned structs to plain Python objects (gaitcont/_types.py). A result's
// fields come from its JSON form (io/json.h, the command line's --json) through one generic
// converter (ToPython); the bindings then add what JSON does not carry: numpy arrays for
// vectors and matrices, complex multipliers, Table / Trajectory objects, timings and reports.
// Numbers are copied, never recomputed, so that they equal the command line's JSON to the
// last digit.
#pragma once

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <complex>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitcont/common/option_name.h"
#include "gaitcont/io/json.h"
#include "gaitcont/poincare/floquet.h"
#include "gaitcont/poincare/gait.h"
#include "gaitcont/poincare/return_map.h"
#include "gaitcont/sim/integrator_options.h"

namespace gaitcont::python {

namespace py = pybind11;

// A parameter set: a model's return map carrying the parameters (bound as gaitcont.Params).
struct Params {
  std::unique_ptr<ReturnMap> map;

  Params() = default;
  explicit Params(std::unique_ptr<ReturnMap> m) : map(std::move(m)) {}
  Params(const Params& other) : map(other.map ? other.map->Clone() : nullptr) {}
  Params& operator=(const Params& other) {
    map = other.map ? other.map->Clone() : nullptr;
    return *this;
  }
};

// The parameter set a computation uses: `source` is None (the model's defaults, Table I for
// torso_biped), a gaitcont.Params, a dict or a path (str / os.PathLike) of a YAML file;
// `model` (None or a name) selects or checks the model; `overrides` (None or a dict) are
// applied on top. Throws std::invalid_argument (ValueError) naming the bad field.
Params ResolveParams(const py::object& source, const py::object& model,
                     const py::object& overrides);

// The integrator options of the keyword arguments rtol, atol, integrator, max_time,
// anticipate_failures, stiff_switching, applied to the map (validated; std::invalid_argument names
// the field).
void ApplyIntegrator(ReturnMap* map, double rtol, double atol, const std::string& integrator,
                     double max_time, bool anticipate_failures, bool stiff_switching);

// Runs `work` with the GIL released on a worker thread, while the calling thread checks for
// Python signals every ~50 ms. On KeyboardInterrupt (or any exception a signal handler
// raises) it requests the library-wide interrupt (common/interrupt.h), waits for the worker to
// wind down, clears the request and re-raises the Python exception; the work's result is then
// discarded. An exception thrown by `work` is rethrown on the calling thread.
void RunInterruptible(const std::function<void()>& work);

template <class R>
R RunInterruptible(const std::function<R()>& work) {
  std::optional<R> result;
  RunInterruptible(std::function<void()>([&] { result.emplace(work()); }));
  return std::move(*result);
}

// An instance of the result class `name` of gaitcont._types, its attributes from `fields`.
py::object MakeResult(const char* name, const py::dict& fields);
// A gaitcont.Table / Trajectory: `rows` x columns.size() values, row-major.
py::object MakeTable(const char* name, const std::vector<std::string>& columns,
                     const std::vector<double>& values);

// numpy conversions (copies).
py::array_t<double> Array(const std::vector<double>& v);
py::array_t<double> Array(const SectionVector& v);
py::array_t<double> Array(const SectionMatrix& m);
// `rows` x `cols`, row-major values.
py::array_t<double> Array2(std::size_t rows, std::size_t cols, const std::vector<double>& values);
// Multipliers as a complex array (re, im copied) and their moduli as computed in C++.
py::array_t<std::complex<double>> ComplexArray(const std::vector<Multiplier>& ms);
py::array_t<double> AbsArray(const std::vector<Multiplier>& ms);
// The multipliers of n points as a complex (n, dim) array and their moduli as (n, dim), NaN
// where a point has fewer than dim.
std::pair<py::array_t<std::complex<double>>, py::array_t<double>> MultiplierArrays(
    const std::vector<const std::vector<Multiplier>*>& rows, std::size_t dim);
// A JSON value as Python objects: null -> None, booleans -> bool, integers -> int, other
// numbers -> float, strings -> str, arrays -> list, objects -> dict (keys in order).
py::object ToPython(const OrderedJson& j);
// A JSON object as a dict (std::invalid_argument if `j` is not an object).
py::dict ToPythonDict(const OrderedJson& j);
// Removes `key` from `d` and returns its value (None when absent).
py::object Pop(py::dict& d, const char* key);
// The map's parameters as {name: value} (numbers and choices), as the JSON's params.
py::dict ParamsDict(const ReturnMap& map);
// A Gait result object from a solved gait (the map supplies names and the report).
py::object GaitObject(const ReturnMap& map, const GaitResult& g, const std::string& solver,
                      const std::string& floquet, py::object trajectory);
// A Python value as a double: an int or float (a numpy number too). Refused, with the reason
// in *why ("a bool", "a str", "an array of shape (2,)", "too large for a double", ...): bools
// (Python's and numpy's: True is not 1 here), strings, arrays, anything without __float__,
// and ints beyond the range of double.
bool AsNumber(const py::handle& value, double* out, std::string* why);
// The same, throwing std::invalid_argument "FIELD: must be a number, not ..." otherwise.
double Number(const py::handle& value, const char* field);

// A list of names from a sequence of str or from one comma-separated str (the command line's
// form); std::invalid_argument naming the field otherwise.
std::vector<std::string> NameList(const py::object& value, const char* field);

// The section coordinates of a Python sequence of the map's dimension, named `field`.
SectionVector ToSection(const py::object& seq, const ReturnMap& map, const char* field);

void BindParams(py::module_& m);
void BindSimulate(py::module_& m);
void BindGait(py::module_& m);
void BindBranch(py::module_& m);
void BindOptimize(py::module_& m);
void BindCurve(py::module_& m);
void BindAnalysis(py::module_& m);

}  // namespace gaitcont::python
