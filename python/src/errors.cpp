// The library's exceptions as Python exceptions: InputError (bad input in a file: file, line,
// field) becomes sweepwatch.InputError, a ValueError whose message is the C++ what() unchanged
// ("FILE:LINE: FIELD: MESSAGE") and whose attributes file, line, field are the C++ ones.

#include <exception>
#include <stdexcept>

#include "binding.hpp"
#include "sweepwatch/core/input_error.hpp"

namespace sweepwatch::python {
namespace {

PyObject* g_input_error = nullptr;  // the sweepwatch.InputError class, alive with the module

void raise_input_error(const InputError& e) {
  py::object err = py::reinterpret_steal<py::object>(PyObject_CallFunction(g_input_error, "s", e.what()));
  if (!err) return;  // the call set the Python error
  err.attr("file") = e.file();
  err.attr("line") = e.line();
  err.attr("field") = e.field();
  PyErr_SetObject(g_input_error, err.ptr());
}

}  // namespace

void set_python_error_from_current_exception() noexcept {
  try {
    throw;
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const py::builtin_exception& e) {
    e.set_error();
  } catch (const InputError& e) {
    try {
      raise_input_error(e);
    } catch (...) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  } catch (const std::invalid_argument& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::bad_alloc&) {
    PyErr_NoMemory();
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  } catch (...) {
    PyErr_SetString(PyExc_RuntimeError, "unknown C++ exception");
  }
}

void bind_errors(py::module_& m) {
  g_input_error = PyErr_NewExceptionWithDoc(
      "sweepwatch.InputError",
      "Bad input in a file. The message is the library's: 'FILE:LINE: FIELD: MESSAGE'; the attributes\n"
      "file (str), line (int, 0 when the whole file) and field (str, '' when the whole line) repeat it.",
      PyExc_ValueError, nullptr);
  if (g_input_error == nullptr) throw py::error_already_set();
  m.add_object("InputError", py::handle(g_input_error));  // the module keeps a reference
  // Every pybind11-dispatched call: InputError as above; std::invalid_argument is ValueError
  // already (pybind11's own translation).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    }
  });
}

}  // namespace sweepwatch::python
