// The library's exceptions as Python ones with the same message: mmgkit.Error and below it
// InputError (also a ValueError; with file, line, column, field), UsageError (a ValueError) and
// SimulationError (a RuntimeError); the command line's usage errors (apps/cli.h UsageError,
// boost::program_options' errors, an unknown command) are UsageErrors. std::invalid_argument
// stays pybind11's ValueError, other std::runtime_errors its RuntimeError.
#include <Python.h>

#include "commands.h"
#include "common.h"
#include "mmgkit/database/input_error.h"

namespace mmgkit::python {
namespace {

// Owned by the module for the interpreter's lifetime (one reference kept, never released).
PyObject* error = nullptr;
PyObject* input_error = nullptr;
PyObject* usage_error = nullptr;
PyObject* simulation_error = nullptr;

PyObject* NewException(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string qualified = std::string("mmgkit.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::handle(type);
  return type;
}

}  // namespace

void RegisterErrors(py::module_& m) {
  error = NewException(m, "Error", PyExc_Exception, "Any error of mmgkit's library.");
  const py::tuple input_bases = py::make_tuple(py::handle(error), py::handle(PyExc_ValueError));
  input_error = NewException(m, "InputError", input_bases.ptr(),
                             "A file mmgkit cannot read: the message names the file, the line "
                             "(and column) and the field; also attributes file, line, column, "
                             "field, message (line and column 0 where unknown).");
  usage_error = NewException(m, "UsageError", input_bases.ptr(),
                             "Arguments mmgkit cannot act on (the command line's usage error).");
  const py::tuple sim_bases = py::make_tuple(py::handle(error), py::handle(PyExc_RuntimeError));
  simulation_error = NewException(m, "SimulationError", sim_bases.ptr(),
                                  "A simulation that diverged or did not finish (when and why).");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      // An instance with the location as attributes, so that callers need not parse the text.
      py::object instance = py::reinterpret_borrow<py::object>(input_error)(e.what());
      instance.attr("file") = e.file();
      instance.attr("line") = e.line();
      instance.attr("column") = e.column();
      instance.attr("field") = e.field();
      instance.attr("message") = e.message();
      PyErr_SetObject(input_error, instance.ptr());
    } catch (const UsageError& e) {
      PyErr_SetString(usage_error, e.what());
    } catch (const boost::program_options::error& e) {
      // An option the command does not take, a value that is not a number, ...: the
      // command line's usage errors too (exit status 2).
      PyErr_SetString(usage_error, e.what());
    } catch (const app::cli::UnknownCommand& e) {
      PyErr_SetString(usage_error, e.what());
    } catch (const SimulationError& e) {
      PyErr_SetString(simulation_error, e.what());
    }
  });
}

}  // namespace mmgkit::python
