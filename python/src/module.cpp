// mobmanip._mobmanip: the compiled half of the Python package (python/mobmanip/ is the other half).

#include <nanobind/nanobind.h>

#include "bindings.hpp"

NB_MODULE(_mobmanip, m) {
  m.doc() = "Bindings of libmobmanip (kinematics), mobmanip_sim (simulator) and mobmanip_render (frames).";
  m.attr("__version__") = MOBMANIP_VERSION;
  mobmanip::python::bind_errors(m);
  mobmanip::python::bind_frame(m);
  mobmanip::python::bind_kinematics(m);
  mobmanip::python::bind_mobile(m);
  mobmanip::python::bind_sensors(m);
  mobmanip::python::bind_sim(m);
  mobmanip::python::bind_render(m);
}
