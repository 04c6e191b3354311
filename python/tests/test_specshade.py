"""Tests of the Python package specshade (python/), run by CTest as python_tests.

PYTHONPATH points at the build tree's package (python/CMakeLists.txt); SPECSHADE_CLI at the
specshade program, whose JSON output the package must reproduce.
"""

import json
import os
import subprocess

import numpy as np
import pytest

import specshade


@pytest.fixture(scope="module")
def colorchecker():
    return specshade.dataset("colorchecker")


@pytest.fixture(scope="module")
def cli_colour():
    """`specshade colour --format json colorchecker`: the CLI's defaults (D65, CIE 1931 2°,
    ASTM E308, 360-780 nm at 5 nm)."""
    cli = os.environ.get("SPECSHADE_CLI")
    if not cli:
        pytest.skip("SPECSHADE_CLI not set (the CLI is not built)")
    out = subprocess.run([cli, "colour", "--format", "json", "colorchecker"], check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out)


def test_dataset_layout(colorchecker):
    wavelengths, values, labels = colorchecker
    assert values.shape == (24, wavelengths.size)  # bands on the last axis
    assert labels[0] == "dark_skin" and len(labels) == 24
    assert wavelengths[0] == 380.0 and np.all(np.diff(wavelengths) > 0)


def test_XYZ_agrees_with_the_cli_to_the_last_digit(colorchecker, cli_colour):
    # nlohmann::json prints doubles with the shortest round-trip digits, so equal floats are
    # equal to the last printed digit.
    wavelengths, values, labels = colorchecker
    samples = cli_colour["samples"]
    assert [s["sample"] for s in samples] == labels
    expected = np.array([s["XYZ"] for s in samples])
    np.testing.assert_array_equal(specshade.spectra_to_XYZ(values, wavelengths), expected)


def test_Lab_and_xy_agree_with_the_cli(colorchecker, cli_colour):
    wavelengths, values, _ = colorchecker
    XYZ = specshade.spectra_to_XYZ(values, wavelengths)
    white = cli_colour["settings"]["illuminants"][0]["white_XYZ"]
    np.testing.assert_array_equal(specshade.XYZ_to_Lab(XYZ, white),
                                  np.array([s["Lab"] for s in cli_colour["samples"]]))
    # The CLI's xy uses the illuminant's white for black; no sample is black.
    np.testing.assert_allclose(specshade.XYZ_to_xy(XYZ), np.array([s["xy"] for s in cli_colour["samples"]]),
                               rtol=0, atol=1e-15)


def test_white_is_100(cli_colour):
    w = np.arange(360.0, 781.0, 5.0)
    XYZ = specshade.spectra_to_XYZ(np.ones(w.size), w)
    assert XYZ.shape == (3,)
    assert XYZ[1] == pytest.approx(100.0, abs=1e-12)
    # The perfect diffuser is the CLI's white (the sum of its weights), up to summation order.
    np.testing.assert_allclose(XYZ, cli_colour["settings"]["illuminants"][0]["white_XYZ"], rtol=1e-14, atol=0)


def test_float32_and_float64_and_leading_shape(colorchecker):
    wavelengths, values, _ = colorchecker
    reference = specshade.spectra_to_XYZ(values, wavelengths)
    chart = values.reshape(4, 6, -1)  # the chart's rows and columns
    XYZ64 = specshade.spectra_to_XYZ(chart, wavelengths)
    assert XYZ64.shape == (4, 6, 3) and XYZ64.dtype == np.float64
    np.testing.assert_allclose(XYZ64.reshape(24, 3), reference, rtol=1e-14, atol=0)
    XYZ32 = specshade.spectra_to_XYZ(chart.astype(np.float32), wavelengths)
    assert XYZ32.dtype == np.float64
    # float32 rounding of reflectances (relative 6e-8) stays below 1e-5 in XYZ.
    np.testing.assert_allclose(XYZ32.reshape(24, 3), reference, rtol=1e-6, atol=1e-5)
    # The float32 values themselves, widened, give the same result as float32 input.
    np.testing.assert_array_equal(
        XYZ32, specshade.spectra_to_XYZ(chart.astype(np.float32).astype(np.float64), wavelengths))


def test_non_contiguous_input_is_copied_not_misread(colorchecker):
    wavelengths, values, _ = colorchecker
    fortran = np.asfortranarray(values)
    strided = np.repeat(values, 2, axis=0)[::2]
    assert not fortran.flags.c_contiguous and not strided.flags.c_contiguous
    reference = specshade.spectra_to_XYZ(values, wavelengths)
    np.testing.assert_array_equal(specshade.spectra_to_XYZ(fortran, wavelengths), reference)
    np.testing.assert_array_equal(specshade.spectra_to_XYZ(strided, wavelengths), reference)


def test_many_spectra_cross_the_block_size(colorchecker):
    # 24 x 700 spectra span several 8192-spectrum blocks of the C++ loop.
    wavelengths, values, _ = colorchecker
    many = np.tile(values, (700, 1))
    XYZ = specshade.spectra_to_XYZ(many, wavelengths)
    np.testing.assert_array_equal(XYZ, np.tile(specshade.spectra_to_XYZ(values, wavelengths), (700, 1)))


def test_settings_change_the_result(colorchecker):
    wavelengths, values, _ = colorchecker
    d65 = specshade.spectra_to_XYZ(values, wavelengths)
    assert not np.allclose(specshade.spectra_to_XYZ(values, wavelengths, illuminant="A"), d65, atol=0.1)
    assert not np.allclose(specshade.spectra_to_XYZ(values, wavelengths, observer="cie1964-10"), d65, atol=0.1)
    ten = specshade.spectra_to_XYZ(values, wavelengths, interval=10, range_nm=(380, 780))
    assert np.allclose(ten, d65, atol=0.1) and not np.array_equal(ten, d65)
    # An illuminant given as arrays equals the same illuminant by name.
    np.testing.assert_allclose(specshade.spectra_to_XYZ(values, wavelengths, illuminant=specshade.illuminant("A")),
                               specshade.spectra_to_XYZ(values, wavelengths, illuminant="A"), rtol=1e-12)


@pytest.mark.parametrize("call, message", [
    (lambda w, v: specshade.spectra_to_XYZ(v.astype(np.int64), w), "float32 or float64"),
    (lambda w, v: specshade.spectra_to_XYZ(v[:, :-1], w), "values on the last axis"),
    (lambda w, v: specshade.spectra_to_XYZ(np.where(v > 0.5, np.nan, v), w), "non-finite"),
    (lambda w, v: specshade.spectra_to_XYZ(v, w - 400.0), "positive finite"),
    (lambda w, v: specshade.spectra_to_XYZ(v, w[::-1]), "strictly increasing"),
    (lambda w, v: specshade.spectra_to_XYZ(v, w, illuminant="D56"), "did you mean"),
    (lambda w, v: specshade.spectra_to_XYZ(v, w, observer="cie2100"), "cie2100"),
    (lambda w, v: specshade.spectra_to_XYZ(v, w, interval=7), "7 nm"),
    (lambda w, v: specshade.spectra_to_XYZ(np.float64(0.5), w), "at least one axis"),
    (lambda w, v: specshade.XYZ_to_Lab(v, None), "3 values on the last axis"),
    (lambda w, v: specshade.delta_E([50, 0, 0], [50, 0, 0], method="cie2100"),
     r"unknown colour difference method 'cie2100' \(did you mean 'cie2000'\?\)"),
    (lambda w, v: specshade.dataset("colourchecker"), "built-in sets"),
])
def test_invalid_input_raises_ValueError(colorchecker, call, message):
    wavelengths, values, _ = colorchecker
    with pytest.raises(ValueError, match=message):
        call(wavelengths, values)


def test_delta_E_methods_and_broadcasting():
    # Sharma, Wu, Dalal (2005), Table 1, pair 1: ΔE00 = 2.0425.
    Lab1, Lab2 = np.array([50.0, 2.6772, -79.7751]), np.array([50.0, 0.0, -82.7485])
    assert specshade.delta_E(Lab1, Lab2) == pytest.approx(2.0425, abs=5e-5)
    assert specshade.delta_E(Lab1, Lab2, method="CIE 2000") == specshade.delta_E(Lab1, Lab2)
    assert specshade.delta_E(Lab1, Lab2, method="cie1976") == pytest.approx(np.linalg.norm(Lab1 - Lab2), rel=1e-15)
    assert specshade.delta_E(Lab1, Lab2, method="cmc") != specshade.delta_E(Lab1, Lab2, method="cie1994")
    many = np.stack([Lab2, Lab1, Lab2]).astype(np.float32)
    d = specshade.delta_E(Lab1.astype(np.float32), many)
    assert d.shape == (3,) and d[1] == 0.0 and d[0] == pytest.approx(2.0425, abs=5e-5)


def test_XYZ_to_xy_and_Lab_shapes_and_values():
    XYZ = np.array([[[95.047, 100.0, 108.883]] * 2] * 3)  # (3, 2, 3)
    xy = specshade.XYZ_to_xy(XYZ)
    assert xy.shape == (3, 2, 2)
    np.testing.assert_allclose(xy[0, 0], [0.3127, 0.3290], atol=1e-4)
    Lab = specshade.XYZ_to_Lab(XYZ.astype(np.float32), white=(95.047, 100.0, 108.883))
    assert Lab.shape == (3, 2, 3)
    np.testing.assert_allclose(Lab[2, 1], [100.0, 0.0, 0.0], atol=1e-4)
    # Black gets the black_xy chromaticity.
    np.testing.assert_array_equal(specshade.XYZ_to_xy(np.zeros(3), black_xy=(0.25, 0.5)), [0.25, 0.5])


def test_illuminant_and_names():
    w, S = specshade.illuminant("d65")
    assert w.shape == S.shape and S[np.searchsorted(w, 560.0)] == pytest.approx(100.0, abs=1e-9)
    assert "D65" in specshade.illuminant_names()
    assert "colorchecker" in specshade.dataset_names()


def test_help_lists_the_functions():
    text = __import__("pydoc").render_doc(specshade)
    for name in specshade.__all__:
        assert name in text
    assert "Y = 100" in specshade.spectra_to_XYZ.__doc__


SCENE = os.path.join(os.path.dirname(__file__), "..", "..", "data", "scenes", "paper_colours_under_A.json")


def test_render_shape_and_overrides():
    image = specshade.render(SCENE, width=64, height=40)
    assert image.shape == (40, 64, 3) and image.dtype == np.float32
    assert np.all(np.isfinite(image)) and image.max() > 0.1 and image.min() >= 0.0


def test_render_dict_equals_file(monkeypatch):
    with open(SCENE) as f:
        scene = json.load(f)
    monkeypatch.chdir(os.path.dirname(SCENE))  # a dict's file names resolve against the working directory
    np.testing.assert_array_equal(specshade.render(scene, path="rgb", width=32, height=20),
                                  specshade.render(SCENE, path="rgb", width=32, height=20))


def test_render_errors():
    with pytest.raises(ValueError, match="path"):
        specshade.render(SCENE, path="fastest", width=8, height=5)
    with pytest.raises(ValueError, match="at least 1 pixel"):
        specshade.render(SCENE, width=0, height=5)
    with pytest.raises(ValueError, match="cannot open"):
        specshade.render(SCENE + ".missing")


def test_XYZ_to_RGB_matches_the_cli(cli_colour):
    # `specshade colour` prints linear sRGB (Y = 1) beside XYZ (Y = 100); the same matrix here.
    cli = cli_colour
    XYZ = np.array([s["XYZ"] for s in cli["samples"]])
    RGB = np.array([s["RGB"] for s in cli["samples"]])
    np.testing.assert_allclose(specshade.XYZ_to_RGB(XYZ, "srgb"), RGB, rtol=0, atol=1e-12)
    # D65's white in sRGB is (1, 1, 1) to the rounding of sRGB's published white.
    np.testing.assert_allclose(specshade.XYZ_to_RGB([95.047, 100.0, 108.883]), [1.0, 1.0, 1.0], atol=1e-3)
    with pytest.raises(ValueError, match="space"):
        specshade.XYZ_to_RGB(XYZ, "srgbx")


def test_rgb_to_spectra_round_trips():
    rgb = np.array([[0.8, 0.2, 0.1], [0.5, 0.5, 0.5], [0.05, 0.6, 0.9]], dtype=np.float32)
    wavelengths, R = specshade.rgb_to_spectra(rgb)
    assert wavelengths.shape == (471,) and wavelengths[0] == 360.0 and wavelengths[-1] == 830.0
    assert R.shape == (3, 471) and R.min() >= 0.0 and R.max() <= 1.0
    # Back to sRGB under D65 (the upsampling convention: 1 nm, Y = 1 for the perfect diffuser).
    XYZ = specshade.spectra_to_XYZ(R, wavelengths, method="integration", interval=1, range_nm=(360, 830))
    np.testing.assert_allclose(specshade.XYZ_to_RGB(XYZ), rgb, atol=2e-3)
    with pytest.raises(ValueError):
        specshade.rgb_to_spectra([1.2, 0.0, 0.0])
    with pytest.raises(ValueError):
        specshade.rgb_to_spectra([0.2, 0.2, 0.2], method="magic")
