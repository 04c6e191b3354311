// The compiled module `specshade._specshade`: numpy arrays in and out of the C++ library.
// Only conversions live here (dtype and shape checks, the GIL, array layout); every number is
// computed by specshade::spectral. Bands / colour components are on the last axis
// (colour-science's convention); any leading shape is kept.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "python/src/bindings.hpp"
#include "shading/render/render_paths.hpp"
#include "shading/render/renderer.hpp"
#include "shading/scene/scene_json.hpp"
#include "spectral/colour/chromatic_adaptation.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/sample_sets.hpp"
#include "spectral/tristimulus.hpp"
#include "spectral/upsampling/upsampling.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace py = pybind11;
using namespace specshade;

namespace {

// Spectra per block of the tristimulus loop: float32 input is widened to double one block at a
// time (8192 x 81 bands = 5 MB), never the whole array.
constexpr py::ssize_t kBlockSpectra = 8192;

// A float32 or float64 array with `components` values on its last axis (0: any number), as it
// is if C-contiguous, else a C-contiguous copy. Other dtypes (integers, float16, big-endian)
// raise ValueError rather than being converted silently.
struct FloatArray {
  py::array array;
  bool single = false;               // float32
  std::vector<py::ssize_t> leading;  // shape without the last axis
  py::ssize_t components = 0;        // length of the last axis
  py::ssize_t count = 1;             // product of the leading shape
};

FloatArray float_array(py::handle object, const std::string& what, py::ssize_t components) {
  py::array a = py::array::ensure(object);
  if (!a) {
    PyErr_Clear();
    throw InvalidArgument(what + ": expected a numpy array");
  }
  FloatArray out;
  if (py::isinstance<py::array_t<float>>(a)) {
    out.single = true;
    out.array = py::array_t<float, py::array::c_style>::ensure(a);
  } else if (py::isinstance<py::array_t<double>>(a)) {
    out.array = py::array_t<double, py::array::c_style>::ensure(a);
  } else {
    throw InvalidArgument(what + ": expected float32 or float64 values, got dtype " + py::str(a.dtype()).cast<std::string>());
  }
  if (out.array.ndim() < 1) throw InvalidArgument(what + ": expected an array with at least one axis, got a scalar");
  out.components = out.array.shape(out.array.ndim() - 1);
  if (components > 0 && out.components != components)
    throw InvalidArgument(what + ": expected " + std::to_string(components) + " values on the last axis, got " +
                          std::to_string(out.components));
  for (py::ssize_t axis = 0; axis + 1 < out.array.ndim(); ++axis) {
    out.leading.push_back(out.array.shape(axis));
    out.count *= out.array.shape(axis);
  }
  return out;
}

// A float64 C-contiguous array of shape leading + (components,).
py::array_t<double> result_array(std::vector<py::ssize_t> shape, py::ssize_t components) {
  shape.push_back(components);
  return py::array_t<double>(shape);
}

// Every colour of input (components In) through f to an output of Out components, with the GIL
// released. f takes and returns Eigen vectors of double.
template <int In, int Out, class F>
py::array_t<double> map_colours(py::handle input, const std::string& what, F f) {
  const FloatArray a = float_array(input, what, In);
  py::array_t<double> out = result_array(a.leading, Out);
  double* o = out.mutable_data();
  const auto run = [&](const auto* data) {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < a.count; ++i) {
      const Eigen::Matrix<double, In, 1> v =
          Eigen::Map<const Eigen::Matrix<std::remove_cv_t<std::remove_pointer_t<decltype(data)>>, In, 1>>(data + i * In)
              .template cast<double>();
      Eigen::Map<Eigen::Matrix<double, Out, 1>>(o + i * Out) = f(v);
    }
  };
  if (a.single) run(static_cast<const float*>(a.array.data()));
  else run(static_cast<const double*>(a.array.data()));
  return out;
}

// A 1-D array of real numbers (any numeric dtype: wavelengths are often integers) as doubles.
std::vector<double> real_vector(py::handle object, const std::string& what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!a) {
    PyErr_Clear();
    throw InvalidArgument(what + ": expected a 1-D array of numbers");
  }
  if (a.ndim() != 1) throw InvalidArgument(what + ": expected a 1-D array, got " + std::to_string(a.ndim()) + " axes");
  return std::vector<double>(a.data(), a.data() + a.size());
}

// Wavelengths in nm: finite and > 0 here; strictly increasing is the library's check.
std::vector<double> wavelengths_nm(py::handle object) {
  std::vector<double> w = real_vector(object, "wavelengths");
  for (double v : w)
    if (!std::isfinite(v) || v <= 0.0)
      throw InvalidArgument("wavelengths: expected positive finite values in nm, got " + py::str(py::float_(v)).cast<std::string>());
  return w;
}

py::array_t<double> to_numpy(const std::vector<double>& v) { return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data()); }

SpectralDistribution light_of(py::handle illuminant) {
  if (py::isinstance<py::str>(illuminant)) return specshade::illuminant(illuminant.cast<std::string>());
  if (!py::isinstance<py::sequence>(illuminant) || py::len(illuminant) != 2) throw InvalidArgument("illuminant: expected a name or a pair (wavelengths, values)");
  const auto pair = illuminant.cast<py::sequence>();
  return SpectralDistribution(wavelengths_nm(pair[0]), real_vector(pair[1], "illuminant values"), "illuminant");
}

// The tristimulus weights of `weights` moved onto the samples' own wavelengths: the library
// folds the resampling into the weights (msds_to_XYZ: W · M), so converting the identity
// (one unit spectrum per band) returns W · M itself, column by column and exactly (a product
// with 1 and zeros adds no rounding). Every block then needs one matrix product only, and the
// result is the one msds_to_XYZ gives for the same spectra (what `specshade colour` computes).
TristimulusWeights weights_on(const std::vector<double>& wavelengths, const TristimulusWeights& weights) {
  if (wavelengths == weights.wavelengths_nm) return weights;
  const auto bands = static_cast<Eigen::Index>(wavelengths.size());
  std::vector<std::string> labels(wavelengths.size());
  const MultiSpectralDistributions unit(wavelengths, Eigen::MatrixXd::Identity(bands, bands), std::move(labels), "samples");
  TristimulusWeights folded = weights;
  folded.name = weights.name + " on the samples' wavelengths";
  folded.matrix = msds_to_XYZ(unit, weights);
  folded.wavelengths_nm = wavelengths;
  return folded;
}

py::array_t<double> spectra_to_XYZ(py::handle values, py::handle wavelengths, py::handle illuminant,
                                   const std::string& observer, const std::string& method,
                                   std::optional<double> interval_nm, std::optional<std::pair<double, double>> range_nm) {
  const std::vector<double> w = wavelengths_nm(wavelengths);
  const FloatArray a = float_array(values, "values", static_cast<py::ssize_t>(w.size()));
  // The defaults of `specshade colour` (cli/colour_options.hpp): 360-780 nm at 5 nm.
  const auto [start, end] = range_nm.value_or(std::pair{360.0, 780.0});
  const SpectralShape shape{start, end, interval_nm.value_or(5.0)};
  shape.validate();
  const SpectralDistribution light = light_of(illuminant);
  const TristimulusWeights weights =
      weights_on(w, tristimulus_weights(parse_observer(observer), &light, parse_tristimulus_method(method), shape));

  py::array_t<double> out = result_array(a.leading, 3);
  const auto bands = static_cast<Eigen::Index>(w.size());
  double* o = out.mutable_data();
  const auto run = [&](const auto* data) {
    py::gil_scoped_release release;
    Eigen::MatrixXd widened;  // float32 blocks as double
    for (py::ssize_t first = 0; first < a.count; first += kBlockSpectra) {
      const auto n = static_cast<Eigen::Index>(std::min(kBlockSpectra, a.count - first));
      // C order (..., bands) is column-major bands x spectra: one column per spectrum.
      Eigen::Map<Eigen::Matrix3Xd> block_out(o + first * 3, 3, n);
      if constexpr (std::is_same_v<std::remove_cv_t<std::remove_pointer_t<decltype(data)>>, float>) {
        widened = Eigen::Map<const Eigen::MatrixXf>(data + first * bands, bands, n).template cast<double>();
        block_out = XYZ_from_sampled(widened, weights);
      } else {
        block_out = XYZ_from_sampled(Eigen::Map<const Eigen::MatrixXd>(data + first * bands, bands, n), weights);
      }
    }
  };
  if (a.single) run(static_cast<const float*>(a.array.data()));
  else run(static_cast<const double*>(a.array.data()));
  return out;
}

// "cie2000", "CIE 2000", "CIE-2000", "cmc", "CMC" ... -> "cie2000", "cmc".
std::string method_key(const std::string& name) {
  std::string key;
  for (unsigned char c : name)
    if (c != ' ' && c != '-' && c != '_') key.push_back(static_cast<char>(std::tolower(c)));
  return key;
}

py::array_t<double> delta_E(py::handle Lab_1, py::handle Lab_2, const std::string& method) {
  using Fn = double (*)(const Eigen::Vector3d&, const Eigen::Vector3d&);
  const std::string key = method_key(method);
  Fn f = nullptr;
  if (key == "cie1976") f = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return delta_E_CIE1976(a, b); };
  else if (key == "cie1994") f = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return delta_E_CIE1994(a, b); };
  else if (key == "cie2000") f = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return delta_E_CIE2000(a, b); };
  else if (key == "cmc") f = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return delta_E_CMC(a, b); };
  else throw InvalidArgument("delta_E: unknown method '" + method + "'; expected cie1976, cie1994, cie2000 or cmc");
  // numpy broadcasting of the two (a single reference colour against many); the broadcast
  // views have zero strides, so float_array copies them to C order.
  const py::tuple both = py::module_::import("numpy").attr("broadcast_arrays")(py::array::ensure(Lab_1), py::array::ensure(Lab_2));
  const FloatArray a = float_array(both[0], "Lab1", 3), b = float_array(both[1], "Lab2", 3);
  py::array_t<double> out(a.leading);
  double* o = out.mutable_data();
  const auto at = [](const FloatArray& x, py::ssize_t i) -> Eigen::Vector3d {
    if (x.single) return Eigen::Map<const Eigen::Vector3f>(static_cast<const float*>(x.array.data()) + 3 * i).cast<double>();
    return Eigen::Map<const Eigen::Vector3d>(static_cast<const double*>(x.array.data()) + 3 * i);
  };
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < a.count; ++i) o[i] = f(at(a, i), at(b, i));
  }
  return out;
}

Eigen::Vector3d white_XYZ(std::optional<py::handle> white) {
  if (!white || white->is_none()) return xy_to_XYZ(D65_xy(), 100.0);
  const std::vector<double> v = real_vector(*white, "white");
  if (v.size() == 2) return xy_to_XYZ(Eigen::Vector2d(v[0], v[1]), 100.0);
  if (v.size() == 3) return Eigen::Vector3d(v[0], v[1], v[2]);
  throw InvalidArgument("white: expected chromaticity xy (2 values) or XYZ (3 values), got " + std::to_string(v.size()));
}

py::tuple dataset_arrays(const std::string& name) {
  const auto builtin = builtin_sample_set_path(name);
  const auto paths = dataset_paths();
  if (!builtin && std::find(paths.begin(), paths.end(), name) == paths.end()) {
    std::string names;
    for (const auto& n : builtin_sample_set_names()) names += (names.empty() ? "" : ", ") + n;
    throw InvalidArgument("dataset: no dataset '" + name + "' (built-in sets: " + names +
                          "; or a path of dataset_names(), such as 'cmfs/cie1931_xyz_2deg.csv')");
  }
  const MultiSpectralDistributions& d = dataset(builtin ? *builtin : name).distributions;
  // One row per sample, bands on the last axis (the library stores one column per sample).
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = d.values().transpose();
  py::array_t<double> values({rows.rows(), rows.cols()}, rows.data());
  return py::make_tuple(to_numpy(d.wavelengths_nm()), values, d.labels());
}

// A scene (a JSON file, or JSON text from a dict) rendered as cli/render_command.cpp does:
// linear CIE 1931 RGB, (height, width, 3) float32 (the renderer's own precision).
py::array_t<float> render_scene(const std::string& scene_source, bool is_json_text, const std::string& path,
                                std::optional<int> width, std::optional<int> height) {
  Scene scene = is_json_text ? read_scene_json(scene_source, "<scene dict>", "") : read_scene_file(scene_source);
  if (width) scene.width = *width;
  if (height) scene.height = *height;
  if (scene.width < 1 || scene.height < 1)
    throw InvalidArgument("render: width and height must be at least 1 pixel, got " + std::to_string(scene.width) +
                          " x " + std::to_string(scene.height));
  RenderOptions options;
  options.path = path == "auto" ? automatic_path(scene) : parse_evaluation_path(path);
  const Render r = [&] {
    py::gil_scoped_release release;
    return render(scene, options);
  }();
  const ImageRGB& image = r.cie_rgb;  // row-major from the top row, R G B interleaved
  return py::array_t<float>({static_cast<py::ssize_t>(image.height()), static_cast<py::ssize_t>(image.width()),
                             py::ssize_t{3}},
                            image.data());
}

// Linear RGB (..., 3) to reflectances (..., 471) on 360-830 nm at 1 nm (the upsampling grid),
// with the wavelengths.
py::tuple rgb_to_spectra_arrays(py::handle rgb, const std::string& space, const std::string& method) {
  const UpsamplingMethod m = parse_upsampling_method(method);
  const UpsamplingSpace& grid = upsampling_space(space);
  const FloatArray a = float_array(rgb, "rgb", 3);
  const auto bands = static_cast<py::ssize_t>(grid.wavelengths_nm.size());
  py::array_t<double> out = result_array(a.leading, bands);
  double* o = out.mutable_data();
  const auto run = [&](const auto* data) {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < a.count; ++i) {
      const Eigen::Vector3d c = Eigen::Map<const Eigen::Matrix<std::remove_cv_t<std::remove_pointer_t<decltype(data)>>, 3, 1>>(
                                    data + 3 * i)
                                    .template cast<double>();
      const SpectralDistribution sd = rgb_to_spectrum(c, space, m);
      for (py::ssize_t b = 0; b < bands; ++b) o[i * bands + b] = sd(grid.wavelengths_nm[static_cast<std::size_t>(b)]);
    }
  };
  if (a.single) run(static_cast<const float*>(a.array.data()));
  else run(static_cast<const double*>(a.array.data()));
  return py::make_tuple(to_numpy(grid.wavelengths_nm), out);
}

}  // namespace

PYBIND11_MODULE(_specshade, m) {
  m.doc() = "specshade's C++ library for Python (the functions are documented in the specshade package).";
  // The library's argument and parse errors carry their message ("FILE:LINE: ..." for input
  // text) to Python as ValueError; its other errors as RuntimeError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidArgument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ParseError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  // The docstrings are in python/specshade/__init__.py, which wraps these with the signatures.
  m.def("spectra_to_XYZ", &spectra_to_XYZ, py::arg("values"), py::arg("wavelengths"), py::arg("illuminant"),
        py::arg("observer"), py::arg("method"), py::arg("interval"), py::arg("range_nm"));
  m.def(
      "XYZ_to_xy",
      [](py::handle XYZ, std::optional<std::pair<double, double>> black_xy) {
        const Eigen::Vector2d black = black_xy ? Eigen::Vector2d(black_xy->first, black_xy->second) : D65_xy();
        return map_colours<3, 2>(XYZ, "XYZ", [black](const Eigen::Vector3d& v) { return XYZ_to_xy(v, black); });
      },
      py::arg("XYZ"), py::arg("black_xy"));
  m.def(
      "XYZ_to_Lab",
      [](py::handle XYZ, std::optional<py::handle> white) {
        const Eigen::Vector3d w = white_XYZ(white);
        return map_colours<3, 3>(XYZ, "XYZ", [w](const Eigen::Vector3d& v) { return XYZ_to_Lab(v, w); });
      },
      py::arg("XYZ"), py::arg("white"));
  m.def("delta_E", &delta_E, py::arg("Lab1"), py::arg("Lab2"), py::arg("method"));
  m.def(
      "XYZ_to_RGB",
      [](py::handle XYZ, const std::string& space, std::optional<py::handle> illuminant_white, const std::string& adaptation) {
        const RGBColourSpace& s = rgb_colour_space(space);
        std::optional<Eigen::Vector3d> white;
        if (illuminant_white && !illuminant_white->is_none()) white = white_XYZ(*illuminant_white);
        const ChromaticAdaptation method = parse_chromatic_adaptation(adaptation);
        // XYZ on the Y = 100 scale in, RGB relative to Y = 1 out (as `specshade colour`).
        return map_colours<3, 3>(XYZ, "XYZ", [&s, white, method](const Eigen::Vector3d& v) {
          return Eigen::Vector3d(specshade::XYZ_to_RGB(v / 100.0, s, white, method));
        });
      },
      py::arg("XYZ"), py::arg("space"), py::arg("illuminant_white"), py::arg("adaptation"));
  m.def("rgb_to_spectra", &rgb_to_spectra_arrays, py::arg("rgb"), py::arg("space"), py::arg("method"));
  m.def(
      "illuminant",
      [](const std::string& name) {
        const SpectralDistribution sd = specshade::illuminant(name);
        return py::make_tuple(to_numpy(sd.wavelengths_nm()), to_numpy(sd.values()));
      },
      py::arg("name"));
  m.def("render", &render_scene, py::arg("scene"), py::arg("is_json_text"), py::arg("path"), py::arg("width"),
        py::arg("height"));
  m.def("illuminant_names", &illuminant_names);
  specshade::python::bind_spectral_images(m);
  m.def("dataset", &dataset_arrays, py::arg("name"));
  m.def("dataset_names", [] {
    std::vector<std::string> names = builtin_sample_set_names();
    for (const auto& path : dataset_paths()) names.push_back(path);
    return names;
  });
}
