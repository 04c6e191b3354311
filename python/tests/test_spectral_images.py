"""Spectral image files from Python: SpectralImageReader, read_spectral_image and
spectral_image_to_XYZ on cubes the tests write (the ColorChecker's measured spectra laid out as
a 6 x 4 chart, 3 x 2 pixels a patch), checked against the arrays they were made from and
against Spectral Python (Debian's python3-spectral), an independent ENVI reader."""

import numpy as np
import pytest

import specshade


@pytest.fixture(scope="module")
def chart():
    """(wavelengths (36,), values float32 (8, 18, 36)): patch p at rows 2 (p // 6) .. +2,
    columns 3 (p % 6) .. +3."""
    wavelengths, values, _ = specshade.dataset("colorchecker")
    patches = values.reshape(4, 6, -1).astype(np.float32)
    return wavelengths, np.repeat(np.repeat(patches, 2, axis=0), 3, axis=1)


def write_envi(folder, name, wavelengths, cube, interleave, dtype=np.float32, byte_order=0, scale=None):
    """An ENVI header + data file of cube (H, W, B) in the given interleave and type."""
    H, W, B = cube.shape
    data = cube if scale is None else np.round(cube * scale)
    layout = {"bsq": (2, 0, 1), "bil": (0, 2, 1), "bip": (0, 1, 2)}[interleave]
    raw = np.ascontiguousarray(data.transpose(layout)).astype(np.dtype(dtype).newbyteorder(">" if byte_order else "<"))
    (folder / f"{name}.img").write_bytes(raw.tobytes())
    type_code = {np.float32: 4, np.float64: 5, np.uint16: 12, np.int16: 2}[dtype]
    lines = ["ENVI", f"samples = {W}", f"lines = {H}", f"bands = {B}", "header offset = 0",
             f"data type = {type_code}", f"interleave = {interleave}", f"byte order = {byte_order}",
             "wavelength units = nm", "wavelength = {" + ", ".join(f"{w:g}" for w in wavelengths) + "}"]
    if scale is not None:
        lines.append(f"reflectance scale factor = {scale:g}")
    (folder / f"{name}.hdr").write_text("\n".join(lines) + "\n")
    return folder / f"{name}.hdr"


@pytest.mark.parametrize("interleave", ["bsq", "bil", "bip"])
def test_read_returns_the_values_written(tmp_path, chart, interleave):
    wavelengths, cube = chart
    header = write_envi(tmp_path, "chart", wavelengths, cube, interleave)
    w, values = specshade.read_spectral_image(header)
    assert values.dtype == np.float32 and values.shape == cube.shape
    np.testing.assert_array_equal(w, wavelengths)
    np.testing.assert_array_equal(values, cube)


def test_big_endian_uint16_with_scale_factor_agrees_with_spectral_python(tmp_path, chart):
    spectral = pytest.importorskip("spectral")
    wavelengths, cube = chart
    header = write_envi(tmp_path, "scaled", wavelengths, cube, "bil", dtype=np.uint16, byte_order=1, scale=10000)
    _, values = specshade.read_spectral_image(header)
    reference = spectral.envi.open(str(header)).load()  # divided by the scale factor, as here
    np.testing.assert_allclose(values, np.asarray(reference, dtype=np.float64), rtol=1e-7, atol=0)
    np.testing.assert_allclose(values, cube, rtol=0, atol=0.5e-4 + 1e-7)  # rounded to 1/10000


def test_reader_reads_rows_and_describes_the_file(tmp_path, chart):
    wavelengths, cube = chart
    reader = specshade.SpectralImageReader(write_envi(tmp_path, "rows", wavelengths, cube, "bip"))
    assert (reader.width, reader.height, reader.bands) == (18, 8, 36)
    assert reader.description == "ENVI bip float32"
    np.testing.assert_array_equal(reader.read_rows(3, 6), cube[3:6])
    assert reader.read_rows(2, 2).shape == (0, 18, 36)
    with pytest.raises(ValueError, match="expected 0 <= y0 <= y1 <= 8"):
        reader.read_rows(4, 9)
    assert reader.rows_per_strip == 8  # 18 x 36 values a row: the whole image is one block


def test_rows_per_strip_is_about_4_mi_values():
    assert specshade.rows_per_strip(1024, 1024, 31) == (4 << 20) // (1024 * 31)
    assert specshade.rows_per_strip(1024, 50, 31) == 50        # at most the image
    assert specshade.rows_per_strip(1 << 20, 10, 81) == 1      # at least one row


def test_image_XYZ_equals_the_XYZ_of_its_values(tmp_path, chart):
    wavelengths, cube = chart
    header = write_envi(tmp_path, "xyz", wavelengths, cube, "bsq")
    expected = specshade.spectra_to_XYZ(cube, wavelengths, illuminant="D50")
    for rows in (None, 1, 3):  # the blocks do not change a value
        XYZ = specshade.spectral_image_to_XYZ(header, illuminant="D50", rows_per_block=rows)
        assert XYZ.shape == (8, 18, 3)
        np.testing.assert_array_equal(XYZ, expected)
    # Patch 19 (white 9.5) at the chart's lower left: the XYZ of its float64 spectrum, but for
    # the float32 storage of the spectrum (relative 2^-24 per band).
    patch = specshade.spectra_to_XYZ(specshade.dataset("colorchecker")[1][18], wavelengths, illuminant="D50")
    np.testing.assert_allclose(XYZ[6, 0], patch, rtol=1e-6, atol=0)


def test_malformed_header_names_the_file_and_line(tmp_path):
    header = tmp_path / "bad.hdr"
    header.write_text("ENVI\nsamples = 4\nlines = x\nbands = 3\ndata type = 4\ninterleave = bsq\n")
    (tmp_path / "bad.img").write_bytes(bytes(4 * 3 * 4))
    with pytest.raises(ValueError, match=r"bad\.hdr:3:"):
        specshade.read_spectral_image(header)


def test_truncated_data_and_unknown_names_are_errors(tmp_path, chart):
    wavelengths, cube = chart
    header = write_envi(tmp_path, "short", wavelengths, cube, "bsq")
    data = tmp_path / "short.img"
    data.write_bytes(data.read_bytes()[:-100])
    with pytest.raises((ValueError, RuntimeError), match="short"):
        specshade.read_spectral_image(header)
    with pytest.raises(ValueError, match="expected an ENVI header"):
        specshade.SpectralImageReader(tmp_path / "picture.tif")
