#include "bindings.hpp"

namespace mobmanip::python {

void bind_mobile(nb::module_& m) {
  (void)m;
}

}  // namespace mobmanip::python
