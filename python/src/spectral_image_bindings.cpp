// Spectral images for Python: `SpectralImageReader` (an ENVI cube or a spectral OpenEXR file
// read by rows, image/spectral_image_source.hpp) and `read_spectral_image` (the whole image).
// Values come out as float32 (H, W, bands), bands on the last axis; the file is read and
// converted without the GIL. The colours of an image are specshade.spectra_to_XYZ of its rows
// (python/specshade/__init__.py: spectral_image_to_XYZ), so a file's XYZ are those of the
// same values in memory.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

#include "image/spectral_image_source.hpp"
#include "python/src/bindings.hpp"
#include "spectral/errors.hpp"

namespace py = pybind11;

namespace specshade::python {

namespace {

// One open file; read_rows may be called from several Python threads (a Dask worker's
// threads), one at a time: the ENVI reader keeps a conversion buffer.
class SpectralImageReader {
 public:
  explicit SpectralImageReader(const std::string& path) : path_(path), source_(open_spectral_image(path)) {}

  std::size_t width() const { return source_->width(); }
  std::size_t height() const { return source_->height(); }
  std::size_t bands() const { return source_->band_count(); }
  std::size_t rows_per_strip() const { return specshade::rows_per_strip(*source_); }
  const std::string& path() const { return path_; }
  std::string description() const { return source_->description(); }
  py::array_t<double> wavelengths() const {
    const std::vector<double>& w = source_->wavelengths_nm();
    return py::array_t<double>(static_cast<py::ssize_t>(w.size()), w.data());
  }

  py::array_t<float> read_rows(std::size_t y0, std::size_t y1) {
    if (y0 > y1 || y1 > height())
      throw InvalidArgument(path_ + ": rows " + std::to_string(y0) + " to " + std::to_string(y1) +
                            ": expected 0 <= y0 <= y1 <= " + std::to_string(height()));
    py::array_t<float> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(y1 - y0), static_cast<py::ssize_t>(width()),
                                                    static_cast<py::ssize_t>(bands())});
    float* data = out.mutable_data();
    const std::size_t count = (y1 - y0) * width() * bands();
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mutex_);
      if (count > 0) source_->read_rows(y0, y1, std::span<float>(data, count));
    }
    return out;
  }

 private:
  std::string path_;
  std::unique_ptr<SpectralImageSource> source_;
  std::mutex mutex_;
};

}  // namespace

void bind_spectral_images(py::module_& m) {
  py::class_<SpectralImageReader>(m, "SpectralImageReader")
      .def(py::init([](const std::filesystem::path& path) { return std::make_unique<SpectralImageReader>(path.string()); }),
           py::arg("path"))
      .def_property_readonly("width", &SpectralImageReader::width)
      .def_property_readonly("height", &SpectralImageReader::height)
      .def_property_readonly("bands", &SpectralImageReader::bands)
      .def_property_readonly("path", &SpectralImageReader::path)
      .def_property_readonly("description", &SpectralImageReader::description)
      .def_property_readonly("wavelengths", &SpectralImageReader::wavelengths)
      .def_property_readonly("rows_per_strip", &SpectralImageReader::rows_per_strip,
                             "Rows of a block of about 4 Mi values (16 MB of float32), as specshade image reads")
      .def("read_rows", &SpectralImageReader::read_rows, py::arg("y0"), py::arg("y1"));
  m.def(
      "read_spectral_image",
      [](const std::filesystem::path& path) {
        SpectralImageReader reader(path.string());
        return py::make_tuple(reader.wavelengths(), reader.read_rows(0, reader.height()));
      },
      py::arg("path"));
  m.def(
      "rows_per_strip",
      [](std::size_t width, std::size_t height, std::size_t bands) { return specshade::rows_per_strip(width, height, bands); },
      py::arg("width"), py::arg("height"), py::arg("bands"),
      "Rows of a block of about 4 Mi values (16 MB of float32) of an image of width x height pixels and `bands` "
      "values a pixel: at least 1, at most height. The block specshade image and spectral_image_to_XYZ read.");
}

}  // namespace specshade::python
