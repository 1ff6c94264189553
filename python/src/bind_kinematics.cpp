#include "bindings.hpp"

namespace mobmanip::python {

void bind_kinematics(nb::module_& m) {
  (void)m;
}

}  // namespace mobmanip::python
