// Conversions (JSON and numpy), the interruptible runner and the result objects shared by the
// bindings.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <stop_token>
#include <thread>

#include "bindings.h"
#include "gaitcont/common/interrupt.h"
#include "gaitcont/io/specs.h"

namespace gaitcont::python {

void ApplyIntegrator(ReturnMap* map, double rtol, double atol, const std::string& integrator,
                     double max_time, bool anticipate_failures, bool stiff_switching) {
  IntegratorOptions io;
  io.anticipate_failures = anticipate_failures;
  io.stiff_switching = stiff_switching;
  io.rtol = rtol;
  io.atol = atol;
  io.max_time = max_time;
  try {
    io.method = IntegrationMethodFromString(integrator);  // names the allowed methods
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("integrator: ") + e.what());
  }
  map->set_integrator(io);  // validates, names the field
}

void RunInterruptible(const std::function<void()>& work) {
  std::mutex mutex;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  bool interrupted = false;
  // This call's own stop request: a KeyboardInterrupt stops this computation (and the worker
  // pools it starts) and leaves any other thread's call running.
  std::stop_source stop;
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      const InterruptScope scope(stop.get_token());
      try {
        work();
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
      cv.notify_all();
    });
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) break;
      }
      py::gil_scoped_acquire acquire;
      // Runs the Python signal handlers (main thread only); a KeyboardInterrupt they raise
      // stays set as the thread's Python error until it is re-raised below.
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        stop.request_stop();  // every stance integration of this call ends within milliseconds
        break;
      }
    }
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  if (error) std::rethrow_exception(error);
}

py::object MakeResult(const char* name, const py::dict& fields) {
  return py::module_::import("gaitcont._types").attr(name)(**fields);
}

py::object MakeTable(const char* name, const std::vector<std::string>& columns,
                     const std::vector<double>& values) {
  const std::size_t k = columns.size();
  const std::size_t n = k == 0 ? 0 : values.size() / k;
  py::tuple names(k);
  for (std::size_t i = 0; i < k; ++i) names[i] = py::str(columns[i]);
  return py::module_::import("gaitcont._types").attr(name)(Array2(n, k, values), names);
}

py::array_t<double> Array(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  auto r = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < v.size(); ++i) r(static_cast<py::ssize_t>(i)) = v[i];
  return a;
}

py::array_t<double> Array(const SectionVector& v) {
  py::array_t<double> a(v.size());
  auto r = a.mutable_unchecked<1>();
  for (Eigen::Index i = 0; i < v.size(); ++i) r(i) = v[i];
  return a;
}

py::array_t<double> Array(const SectionMatrix& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) r(i, j) = m(i, j);
  return a;
}

py::array_t<double> Array2(std::size_t rows, std::size_t cols, const std::vector<double>& values) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j)
      r(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = values[i * cols + j];
  return a;
}

std::pair<py::array_t<std::complex<double>>, py::array_t<double>> MultiplierArrays(
    const std::vector<const std::vector<Multiplier>*>& rows, std::size_t dim) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  const auto d = static_cast<py::ssize_t>(dim);
  py::array_t<std::complex<double>> mu({n, d});
  py::array_t<double> abs({n, d});
  auto m = mu.mutable_unchecked<2>();
  auto a = abs.mutable_unchecked<2>();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (py::ssize_t i = 0; i < n; ++i) {
    const std::vector<Multiplier>& row = *rows[static_cast<std::size_t>(i)];
    for (py::ssize_t j = 0; j < d; ++j) {
      const bool have = static_cast<std::size_t>(j) < row.size();
      const Multiplier* x = have ? &row[static_cast<std::size_t>(j)] : nullptr;
      m(i, j) = have ? std::complex<double>(x->re, x->im) : std::complex<double>(nan, nan);
      a(i, j) = have ? x->abs : nan;
    }
  }
  return {mu, abs};
}

py::array_t<std::complex<double>> ComplexArray(const std::vector<Multiplier>& ms) {
  py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(ms.size()));
  auto r = a.mutable_unchecked<1>();
  for (std::size_t i = 0; i < ms.size(); ++i)
    r(static_cast<py::ssize_t>(i)) = std::complex<double>(ms[i].re, ms[i].im);
  return a;
}

py::array_t<double> AbsArray(const std::vector<Multiplier>& ms) {
  std::vector<double> v;
  v.reserve(ms.size());
  for (const auto& m : ms) v.push_back(m.abs);
  return Array(v);
}

py::object ToPython(const OrderedJson& j) {
  using Type = OrderedJson::value_t;
  switch (j.type()) {
    case Type::null:
      return py::none();
    case Type::boolean:
      return py::bool_(j.get<bool>());
    case Type::number_integer:
      return py::int_(j.get<std::int64_t>());
    case Type::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case Type::number_float:
      return py::float_(j.get<double>());
    case Type::string:
      return py::str(j.get_ref<const std::string&>());
    case Type::array: {
      py::list list;
      for (const auto& item : j) list.append(ToPython(item));
      return list;
    }
    case Type::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = ToPython(value);
      return dict;
    }
    case Type::binary:
    case Type::discarded:
      break;
  }
  throw std::invalid_argument(
      fmt::format("a JSON value of type {} has no Python form", j.type_name()));
}

py::dict ToPythonDict(const OrderedJson& j) {
  if (!j.is_object()) {
    throw std::invalid_argument(fmt::format("expected a JSON object, not {}", j.type_name()));
  }
  return ToPython(j).cast<py::dict>();
}

py::object Pop(py::dict& d, const char* key) { return d.attr("pop")(key, py::none()); }

py::dict ParamsDict(const ReturnMap& map) { return ToPythonDict(JsonParams(map)); }

bool AsNumber(const py::handle& value, double* out, std::string* why) {
  const std::string type = py::str(value.get_type().attr("__name__"));
  auto fail = [why](std::string reason) {
    *why = std::move(reason);
    return false;
  };
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value)) return fail("a " + type);
  if (py::isinstance<py::bool_>(value)) return fail("a bool");
  if (py::hasattr(value, "dtype") && py::hasattr(value.attr("dtype"), "kind")) {
    const std::string kind = py::str(value.attr("dtype").attr("kind"));
    if (kind == "b") return fail(fmt::format("a bool ({})", type));
    // numpy's complex scalars convert to float by dropping the imaginary part.
    if (kind == "c") return fail(fmt::format("a complex number ({})", type));
  }
  if (py::hasattr(value, "shape") && py::isinstance<py::tuple>(value.attr("shape")) &&
      py::len(value.attr("shape")) > 0) {
    return fail(fmt::format("an array of shape {}", std::string(py::str(value.attr("shape")))));
  }
  if (!py::hasattr(value, "__float__")) return fail(fmt::format("a {} (not a number)", type));
  PyObject* f = PyNumber_Float(value.ptr());
  if (f == nullptr) {
    const bool overflow = PyErr_ExceptionMatches(PyExc_OverflowError) != 0;
    PyErr_Clear();
    return fail(overflow ? fmt::format("a {} too large for a double (above about 1.8e308)", type)
                         : fmt::format("a {} that is not a number", type));
  }
  *out = PyFloat_AsDouble(f);
  Py_DECREF(f);
  return true;
}

std::vector<std::string> NameList(const py::object& value, const char* field) {
  std::vector<std::string> out;
  if (py::isinstance<py::str>(value)) return ParseNameList(value.cast<std::string>(), field);
  if (!py::isinstance<py::iterable>(value)) {
    throw std::invalid_argument(
        fmt::format("{}: a list of names or a comma-separated str, not {}", field,
                    std::string(py::str(py::type::of(value).attr("__name__")))));
  }
  for (const py::handle item : value) {
    if (!py::isinstance<py::str>(item)) {
      throw std::invalid_argument(
          fmt::format("{}: the names must be str, not {}", field, std::string(py::repr(item))));
    }
    out.push_back(item.cast<std::string>());
  }
  return out;
}

double Number(const py::handle& value, const char* field) {
  double x = 0.0;
  std::string why;
  if (!AsNumber(value, &x, &why)) {
    throw std::invalid_argument(fmt::format("{}: must be a number, not {}", field, why));
  }
  return x;
}

SectionVector ToSection(const py::object& seq, const ReturnMap& map, const char* field) {
  const auto names = map.section_names();
  std::string expected;
  for (const auto& n : names) expected += (expected.empty() ? "" : ", ") + n;
  if (py::isinstance<py::str>(seq) || !py::hasattr(seq, "__len__")) {
    throw std::invalid_argument(
        fmt::format("{}: expected a sequence of {} numbers ({})", field, map.dim(), expected));
  }
  const auto n = static_cast<int>(py::len(seq));
  if (n != map.dim()) {
    throw std::invalid_argument(
        fmt::format("{}: has {} numbers; {} are needed ({})", field, n, map.dim(), expected));
  }
  SectionVector z(map.dim());
  int i = 0;
  for (const py::handle item : seq) {
    double x = 0.0;
    std::string why;
    if (!AsNumber(item, &x, &why)) {
      throw std::invalid_argument(fmt::format("{}: element {} ({}) is not a number: {}", field, i,
                                              names[static_cast<std::size_t>(i)], why));
    }
    if (!std::isfinite(x)) {
      throw std::invalid_argument(fmt::format("{}: element {} ({}) is not finite", field, i,
                                              names[static_cast<std::size_t>(i)]));
    }
    z[i++] = x;
  }
  return z;
}

}  // namespace gaitcont::python
