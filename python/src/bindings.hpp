#pragma once
// The parts of the module `_specshade` defined outside module.cpp, each registering its
// functions and classes on the module.
#include <pybind11/pybind11.h>

namespace specshade::python {

void bind_spectral_images(pybind11::module_& m);  // spectral_image_bindings.cpp

}  // namespace specshade::python
