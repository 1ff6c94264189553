// The package's exceptions: the simulator's InputError and OutputError as Python types, so that a world
// file's FILE:LINE message reaches Python unchanged.

#include <nanobind/nanobind.h>

#include "bindings.hpp"
#include "mobmanip/sim/error.hpp"

namespace mobmanip::python {

void bind_errors(nb::module_& m) {
  // mobmanip.Error <- mobmanip.InputError (also a ValueError), mobmanip.OutputError (also an OSError)
  // the types live as long as the interpreter: plain references, never released at exit
  static PyObject* error = PyErr_NewExceptionWithDoc(
      "mobmanip.Error", "Base class of the errors mobmanip raises itself.", PyExc_Exception, nullptr);
  nb::object input_bases = nb::make_tuple(nb::handle(error), nb::handle(PyExc_ValueError));
  static PyObject* input = PyErr_NewExceptionWithDoc(
      "mobmanip.InputError",
      "Bad input: a world file, URDF, override or option; the message is one line, FILE:LINE: what.", input_bases.ptr(),
      nullptr);
  nb::object output_bases = nb::make_tuple(nb::handle(error), nb::handle(PyExc_OSError));
  static PyObject* output = PyErr_NewExceptionWithDoc(
      "mobmanip.OutputError", "An output (telemetry, summary, frames) that could not be written.", output_bases.ptr(),
      nullptr);
  m.attr("Error") = nb::handle(error);
  m.attr("InputError") = nb::handle(input);
  m.attr("OutputError") = nb::handle(output);
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const sim::InputError& e) {
      PyErr_SetString(input, e.what());
    } catch (const sim::OutputError& e) {
      PyErr_SetString(output, e.what());
    }
  });
}

}  // namespace mobmanip::python
