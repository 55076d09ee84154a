// The SPH fluid in its user's terms in the compiled Python layer: ktc._ktc.sph_dilute (the
// description's options from the keywords, its columns as one-element arrays).
#include "binding_support.hpp"
#include "method_binding.hpp"

#include <ktc/sph/sph_transport.hpp>

namespace py = pybind11;

void bind_sph(py::module_& m) {
  m.def("sph_dilute", [](const py::dict& options) {
    const auto& method = ktc::sph_dilute_method();
    ktc::SphTransportOptions o;
    ktcpy::apply_method_options(method, options, o);
    const ktc::SphTransportResult r = ktcpy::interruptible([&] { return ktc::sph_dilute_transport(o); });
    ktcpy::Columns c = ktcpy::columns(1, method.column_names());
    for (const auto& col : method.columns) c.at(col.name)[0] = ktcpy::column_code(col, r);
    return ktcpy::to_dict(c);
  }, py::arg("options"), "ktc::sph_dilute_transport with the options of ktc::sph_dilute_method() (ktc/sph/sph_transport.hpp)");
}
