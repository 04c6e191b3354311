// The compiled module `specshade._specshade`: numpy arrays in and out of the C++ library.
// Only conversions live here (dtype and shape checks, the GIL, array layout); every number is
// computed by specshade::spectral. Bands / colour components are on the last axis
// (colour-science's convention); any leading shape is kept.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "python/src/bindings.hpp"
#include "analysis/comparison.hpp"
#include "analysis/comparison_json.hpp"
#include "shading/render/render_paths.hpp"
#include "shading/render/renderer.hpp"
#include "shading/render/rgb_lights.hpp"
#include "shading/scene/scene_json.hpp"
#include "spectral/colour/chromatic_adaptation.hpp"
#include "spectral/colour/cct.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/quality/colour_fidelity_index.hpp"
#include "spectral/quality/colour_rendering_index.hpp"
#include "spectral/sample_sets.hpp"
#include "spectral/tristimulus.hpp"
#include "spectral/tristimulus_cache.hpp"
#include "spectral/upsampling/upsampling.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace py = pybind11;
using namespace specshade;

namespace {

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
  if (w.empty()) throw InvalidArgument("wavelengths: expected at least one wavelength, got none");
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

// The weights of one call, from the process's cache (spectral/tristimulus_cache.hpp): built
// once per illuminant, observer, method, shape and samples' wavelengths, and moved onto those
// wavelengths as msds_to_XYZ does, so that the result is `specshade colour`'s to the last bit
// and a call on one spectrum costs microseconds instead of the ~0.1 ms of building them.
std::shared_ptr<const TristimulusWeights> cached_weights(std::vector<double> wavelengths, py::handle illuminant,
                                                         const std::string& observer, const std::string& method,
                                                         std::optional<double> interval_nm,
                                                         std::optional<std::pair<double, double>> range_nm) {
  TristimulusWeightsKey key;
  // The defaults of `specshade colour` (cli/colour_options.hpp): 360-780 nm at 5 nm.
  const auto [start, end] = range_nm.value_or(std::pair{360.0, 780.0});
  key.shape = SpectralShape{start, end, interval_nm.value_or(5.0)};
  key.shape.validate();
  key.observer = parse_observer(observer);
  key.method = parse_tristimulus_method(method);
  if (py::isinstance<py::str>(illuminant)) {
    key.illuminant_name = illuminant.cast<std::string>();
    // An empty name would mean emissive to the cache; here it is a mistake.
    if (key.illuminant_name.empty()) throw InvalidArgument("illuminant: expected a name such as 'D65', got ''");
  } else {
    key.illuminant_spd = light_of(illuminant);
  }
  key.sample_wavelengths_nm = std::move(wavelengths);
  py::gil_scoped_release release;  // a miss builds the weights (up to milliseconds)
  return tristimulus_weights_cache().get(key);
}

py::array_t<double> spectra_to_XYZ(py::handle values, py::handle wavelengths, py::handle illuminant,
                                   const std::string& observer, const std::string& method,
                                   std::optional<double> interval_nm, std::optional<std::pair<double, double>> range_nm) {
  std::vector<double> w = wavelengths_nm(wavelengths);
  const FloatArray a = float_array(values, "values", static_cast<py::ssize_t>(w.size()));
  const std::shared_ptr<const TristimulusWeights> weights =
      cached_weights(std::move(w), illuminant, observer, method, interval_nm, range_nm);
  py::array_t<double> out = result_array(a.leading, 3);
  const auto size = static_cast<std::size_t>(a.count * a.components);
  const std::span<double> XYZ(out.mutable_data(), static_cast<std::size_t>(a.count) * 3);
  py::gil_scoped_release release;
  if (a.single) XYZ_from_packed(std::span(static_cast<const float*>(a.array.data()), size), *weights, XYZ);
  else XYZ_from_packed(std::span(static_cast<const double*>(a.array.data()), size), *weights, XYZ);
  return out;
}

// ΔE of every pair of colours of two broadcast arrays of L*a*b*.
py::array_t<double> delta_E_arrays(py::handle Lab_1, py::handle Lab_2, const std::string& method, bool textiles, double l,
                                   double c, double k_L, double k_C, double k_H) {
  const DeltaEMethod m = parse_delta_E_method(method);
  DeltaEParameters parameters;
  parameters.application = textiles ? CIE1994Application::Textiles : CIE1994Application::GraphicArts;
  parameters.l = l;
  parameters.c = c;
  parameters.k_L = k_L;
  parameters.k_C = k_C;
  parameters.k_H = k_H;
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
    for (py::ssize_t i = 0; i < a.count; ++i) o[i] = delta_E(m, at(a, i), at(b, i), parameters);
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

// A light source for the quality metrics: an illuminant name (values None), as `specshade
// light NAME` reads it (its table's own interpolation), or (wavelengths, values) as `specshade
// light FILE` reads a column (Interpolation::Auto, constant extrapolation).
SpectralDistribution light_source(py::handle wavelengths, py::handle values) {
  if (values.is_none()) {
    if (!py::isinstance<py::str>(wavelengths))
      throw InvalidArgument("light source: expected wavelengths and values, or an illuminant name such as 'F2'");
    return specshade::illuminant(wavelengths.cast<std::string>());
  }
  return SpectralDistribution(wavelengths_nm(wavelengths), real_vector(values, "values"), "values");
}

template <std::size_t N>
py::array_t<double> to_numpy(const std::array<double, N>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(N), v.data());
}

py::dict colour_rendering_index_dict(py::handle wavelengths, py::handle values, double interval_nm) {
  const SpectralDistribution sd = light_source(wavelengths, values);
  const ColourRenderingIndex cri = [&] {
    py::gil_scoped_release release;
    return colour_rendering_index(sd, {.interval_nm = interval_nm});
  }();
  py::dict d;
  d["Ra"] = cri.Ra;
  d["R"] = to_numpy(cri.R);
  d["delta_E"] = to_numpy(cri.delta_E);
  d["CCT"] = cri.CCT_K;
  d["Duv"] = cri.Duv;
  d["reference"] = cri.reference;
  d["DC"] = cri.DC;
  d["DC_within_tolerance"] = cri.DC_within_tolerance;
  d["interval_nm"] = cri.interval_nm;
  d["method"] = cri.method;
  d["name"] = cri.name;
  return d;
}

py::dict colour_fidelity_index_dict(py::handle wavelengths, py::handle values, double interval_nm) {
  const SpectralDistribution sd = light_source(wavelengths, values);
  const ColourFidelityIndex cfi = [&] {
    py::gil_scoped_release release;
    return colour_fidelity_index(sd, {.interval_nm = interval_nm});
  }();
  constexpr py::ssize_t kBins = 16;
  py::array_t<int> count(kBins);
  py::array_t<double> ab_test({kBins, py::ssize_t{2}}), ab_reference({kBins, py::ssize_t{2}}), R_f(kBins), R_cs(kBins),
      R_hs(kBins);
  for (py::ssize_t j = 0; j < kBins; ++j) {
    const TM30HueBin& bin = cfi.hue_bins[static_cast<std::size_t>(j)];
    count.mutable_at(j) = bin.sample_count;
    ab_test.mutable_at(j, 0) = bin.ab_test.x();
    ab_test.mutable_at(j, 1) = bin.ab_test.y();
    ab_reference.mutable_at(j, 0) = bin.ab_reference.x();
    ab_reference.mutable_at(j, 1) = bin.ab_reference.y();
    R_f.mutable_at(j) = bin.R_f;
    R_cs.mutable_at(j) = bin.R_cs_percent;
    R_hs.mutable_at(j) = bin.R_hs;
  }
  py::dict bins;
  bins["sample_count"] = count;
  bins["ab_test"] = ab_test;
  bins["ab_reference"] = ab_reference;
  bins["R_f"] = R_f;
  bins["R_cs_percent"] = R_cs;
  bins["R_hs"] = R_hs;
  py::dict d;
  d["R_f"] = cfi.R_f;
  d["R_g"] = cfi.R_g;
  d["R_f_i"] = to_numpy(cfi.R_f_i);
  d["delta_E_i"] = to_numpy(cfi.delta_E_i);
  d["hue_bins"] = bins;
  d["CCT"] = cfi.CCT_K;
  d["Duv"] = cfi.Duv;
  d["reference"] = cfi.reference;
  d["reference_daylight_fraction"] = cfi.reference_daylight_fraction;
  d["interval_nm"] = cfi.interval_nm;
  d["method"] = cfi.method;
  d["name"] = cfi.name;
  return d;
}

// `specshade compare`'s metrics of a scene (a JSON file, or JSON text from a dict) as the JSON
// text of its --json file (analysis/comparison_json.hpp).
std::string compare_scene_json(const std::string& scene_source, bool is_json_text, const std::string& lights,
                               std::optional<int> width, std::optional<int> height) {
  Scene scene = is_json_text ? read_scene_json(scene_source, "<scene dict>", "") : read_scene_file(scene_source);
  if (width) scene.width = *width;
  if (height) scene.height = *height;
  if (scene.width < 1 || scene.height < 1)
    throw InvalidArgument("compare: width and height must be at least 1 pixel, got " + std::to_string(scene.width) +
                          " x " + std::to_string(scene.height));
  const RGBLights assumption = parse_rgb_lights(lights);
  py::gil_scoped_release release;
  const SceneComparison c = compare_scene(scene, assumption);
  return comparison_metrics_json(c, scene, is_json_text ? "<scene dict>" : scene_source);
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
  m.def("delta_E", &delta_E_arrays, py::arg("Lab1"), py::arg("Lab2"), py::arg("method"), py::arg("textiles"), py::arg("l"),
        py::arg("c"), py::arg("k_L"), py::arg("k_C"), py::arg("k_H"));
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
  m.def("colour_rendering_index", &colour_rendering_index_dict, py::arg("wavelengths"), py::arg("values"),
        py::arg("interval"));
  m.def("colour_fidelity_index", &colour_fidelity_index_dict, py::arg("wavelengths"), py::arg("values"),
        py::arg("interval"));
  m.def(
      "xy_to_CCT",
      [](py::handle xy, const std::string& observer) {
        const Observer o = parse_observer(observer);
        return map_colours<2, 2>(xy, "xy", [o](const Eigen::Vector2d& v) {
          const CorrelatedColourTemperature t = specshade::xy_to_CCT(v, o);
          return Eigen::Vector2d(t.cct_kelvin, t.Duv);
        });
      },
      py::arg("xy"), py::arg("observer"));
  m.def("compare", &compare_scene_json, py::arg("scene"), py::arg("is_json_text"), py::arg("lights"), py::arg("width"),
        py::arg("height"));
  specshade::python::bind_spectral_images(m);
  m.def("dataset", &dataset_arrays, py::arg("name"));
  m.def("dataset_names", [] {
    std::vector<std::string> names = builtin_sample_set_names();
    for (const auto& path : dataset_paths()) names.push_back(path);
    return names;
  });
}
