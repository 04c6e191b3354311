"""Tests of specshade's colour differences, light-source metrics and scene comparison against
the CLI (`specshade delta-e`, `light`, `compare`: their JSON) and published values; and of the
weights cache behind spectra_to_XYZ.

SPECSHADE_CLI names the specshade program (python/CMakeLists.txt); without it the CLI
comparisons are skipped. nlohmann::json prints doubles with the shortest digits that read back
as the same double, so equality with the parsed JSON is equality to the last bit.
"""

import json
import os
import subprocess

import numpy as np
import pytest

import specshade

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "data")


def run_cli(*args):
    cli = os.environ.get("SPECSHADE_CLI")
    if not cli:
        pytest.skip("SPECSHADE_CLI not set (the CLI is not built)")
    return subprocess.run([cli, *args], check=True, capture_output=True, text=True).stdout


@pytest.fixture(scope="module")
def colorchecker_Lab():
    """L*a*b* of the BabelColor and Ohta ColorCheckers under D65 (the CLI's defaults), by name,
    relative to the CLI's own white."""
    white = json.loads(run_cli("colour", "--format", "json", "colorchecker"))["settings"]["illuminants"][0]["white_XYZ"]
    out = {}
    for name in ("colorchecker", "colorchecker-ohta"):
        wavelengths, values, labels = specshade.dataset(name)
        Lab = specshade.XYZ_to_Lab(specshade.spectra_to_XYZ(values, wavelengths), white)
        out[name] = dict(zip(labels, Lab))
    return out


@pytest.mark.parametrize("python_args, cli_args", [
    ({"method": "cie2000"}, []),
    ({"method": "CIE 2000", "k_L": 2.0, "k_C": 1.5, "k_H": 0.5}, ["--kl", "2", "--kc", "1.5", "--kh", "0.5"]),
    ({"method": "cie1976"}, ["--method", "cie1976"]),
    ({"method": "cie1994"}, ["--method", "CIE1994"]),
    ({"method": "cmc"}, ["--method", "cmc"]),
    ({"method": "CMC", "l": 1.0, "c": 1.0}, ["--method", "cmc", "--cmc", "1:1"]),
])
def test_delta_E_equals_the_cli(colorchecker_Lab, python_args, cli_args):
    cli = json.loads(run_cli("delta-e", "--format", "json", *cli_args, "colorchecker", "colorchecker-ohta"))
    reference, test = colorchecker_Lab["colorchecker"], colorchecker_Lab["colorchecker-ohta"]
    names = [s["sample"] for s in cli["samples"]]  # the test file's order, matched by name
    assert len(names) == 24
    expected = np.array([s["dE"] for s in cli["samples"]])
    dE = specshade.delta_E(np.array([reference[n] for n in names]), np.array([test[n] for n in names]), **python_args)
    assert dE.shape == (24,) and dE.max() > 1.0
    np.testing.assert_array_equal(dE, expected)


def test_delta_E_parameters_against_colour_science():
    # colour-science 0.4.6 colour/difference/tests/test_delta_e.py (the reference colour and
    # test colours of TestDelta_E_CIE1994, _CMC and _CIE2000; 8+ decimals published).
    reference = np.array([100.0, 21.57210357, 272.22819350])
    s1 = np.array([100.0, 426.67945353, 72.39590835])
    s3 = np.array([100.0, 8.32281957, -73.58297716])
    assert specshade.delta_E(reference, s1, "cie1994") == pytest.approx(83.779225500887094, abs=1e-7)
    assert specshade.delta_E(reference, s1, "cie1994", textiles=True) == pytest.approx(88.335553057506502, abs=1e-7)
    assert specshade.delta_E(reference, s1, "cmc") == pytest.approx(172.70477129, abs=1e-7)
    assert specshade.delta_E(reference, s3, "cmc", l=1, c=1) == pytest.approx(121.71841479, abs=1e-7)
    # colour-science's textiles=True for CIEDE2000 is k_L = 2.
    s1_dark = np.array([50.0, 426.67945353, 72.39590835])
    assert specshade.delta_E(reference, s1_dark, k_L=2) == pytest.approx(95.79205352, abs=1e-7)
    assert specshade.delta_E(reference, s1, "ciede2000") == pytest.approx(94.03564903, abs=1e-7)
    # Parameters of other formulas are ignored; invalid ones are refused with the library's message.
    assert specshade.delta_E(reference, s1, "cie1976", l=5, k_L=3) == pytest.approx(451.713301974, abs=1e-8)
    with pytest.raises(ValueError, match="l and c must be finite and > 0"):
        specshade.delta_E(reference, s1, "cmc", l=0)
    with pytest.raises(ValueError, match="k_L, k_C and k_H"):
        specshade.delta_E(reference, s1, k_H=-1)
    with pytest.raises(ValueError, match=r"did you mean 'cmc'"):
        specshade.delta_E(reference, s1, "cnc")


@pytest.fixture(scope="module")
def light_cli():
    cli = json.loads(run_cli("light", "--format", "json", "F2", "F11", "LED-B3"))
    return {s["sample"]: s for s in cli["samples"]}


def assert_metrics_equal_cli(cri, cfi, row):
    assert cri["Ra"] == row["CRI_Ra"]
    np.testing.assert_array_equal(cri["R"], row["CRI_R"])
    assert (cri["CCT"], cri["Duv"], cri["DC"]) == (row["CCT_K"], row["Duv"], row["CRI_DC"])
    assert cri["DC_within_tolerance"] == row["CRI_DC_within_tolerance"]
    assert cri["reference"] == row["CRI_reference"]
    assert (cfi["R_f"], cfi["R_g"]) == (row["CFI_Rf"], row["TM30_Rg"])
    assert cfi["reference"] == row["CFI_reference"]


@pytest.mark.parametrize("name", ["F2", "F11", "LED-B3"])
def test_light_metrics_of_named_illuminants_equal_the_cli(light_cli, name):
    cri = specshade.colour_rendering_index(name)
    cfi = specshade.colour_fidelity_index(name)
    assert cri["R"].shape == (14,) and cfi["R_f_i"].shape == (99,)
    assert_metrics_equal_cli(cri, cfi, light_cli[name])


def test_light_metrics_of_arrays_equal_the_cli_on_a_file(tmp_path):
    # A column of a CSV file and the same numbers as arrays (both read with Sprague on the
    # uniform 5 nm grid; the named F11 uses its table's linear interpolation instead).
    wavelengths, values = specshade.illuminant("F11")
    path = tmp_path / "lamp.csv"
    path.write_text("wavelength_nm,lamp\n" + "".join(f"{w!r},{v!r}\n" for w, v in zip(wavelengths, values)))
    row = json.loads(run_cli("light", "--format", "json", str(path)))["samples"][0]
    cri = specshade.colour_rendering_index(wavelengths, values)
    cfi = specshade.colour_fidelity_index(wavelengths.astype(int), values)  # integer wavelengths accepted
    assert_metrics_equal_cli(cri, cfi, row)
    # The interpolation matters at 1 nm (CIE 224), so the named lamp differs from the arrays.
    assert cfi["R_f"] != specshade.colour_fidelity_index("F11")["R_f"]


def test_light_metrics_against_published_values():
    # CIE 015:2018 Table 10.1: Ra of F2 64, F11 83 (integers).
    assert round(specshade.colour_rendering_index("F2")["Ra"]) == 64
    assert round(specshade.colour_rendering_index("F11")["Ra"]) == 83
    # colour-science 0.4 colour/quality/tests/test_tm3018.py, from the IES TM-30-18 spreadsheet:
    # FL2 R_f 70, R_g 86, CCT 4225 K, Duv 0.0019.
    cfi = specshade.colour_fidelity_index("F2")
    assert cfi["R_f"] == pytest.approx(70.0, abs=0.51) and cfi["R_g"] == pytest.approx(86.0, abs=0.51)
    assert cfi["CCT"] == pytest.approx(4225.0, abs=1.0) and cfi["Duv"] == pytest.approx(0.0019, abs=6e-5)
    bins = cfi["hue_bins"]
    assert bins["sample_count"].sum() == 99 and bins["ab_test"].shape == (16, 2)
    assert set(bins) == {"sample_count", "ab_test", "ab_reference", "R_f", "R_cs_percent", "R_hs"}
    # R_f is the rescaled mean of the samples' ΔE' (CIE 224:2017 eq. 6, c_f = 6.73).
    assert cfi["R_f"] == pytest.approx(10 * np.log(np.exp((100 - 6.73 * cfi["delta_E_i"].mean()) / 10) + 1), rel=1e-12)
    # CIE 13.3 at 1 nm instead of 5 nm changes Ra a little.
    one = specshade.colour_rendering_index("F2", interval=1)
    assert one["interval_nm"] == 1.0 and one["Ra"] != specshade.colour_rendering_index("F2")["Ra"]
    assert one["Ra"] == pytest.approx(64.2, abs=0.5)


def test_light_metric_errors():
    w = np.arange(400.0, 701.0, 5.0)  # does not span 380-780 nm
    with pytest.raises(ValueError, match="380-780"):
        specshade.colour_rendering_index(w, np.ones_like(w))
    with pytest.raises(ValueError, match="interval"):
        specshade.colour_fidelity_index("F2", interval=2)
    with pytest.raises(ValueError, match="did you mean 'F11'"):
        specshade.colour_rendering_index("F111")
    with pytest.raises(ValueError, match="wavelengths and values"):
        specshade.colour_rendering_index(np.arange(380.0, 781.0))


def test_xy_to_CCT(light_cli):
    # The CLI's CCT is that of the chromaticity its CRI sums at 5 nm over 380-780 nm; for a
    # lamp tabulated there at 5 nm its printed x, y are the same sums in another order, so
    # the CCT agrees to the search's tolerance (LED-B3's 1 nm table is summed at 1 nm for x, y).
    for row in (light_cli["F2"], light_cli["F11"]):
        CCT, Duv = specshade.xy_to_CCT([row["x"], row["y"]])
        assert CCT == pytest.approx(row["CCT_K"], rel=1e-9) and Duv == pytest.approx(row["Duv"], abs=1e-9)
    # CIE 015:2018 Table 5: illuminant A (x, y) = (0.44758, 0.40745) is a Planckian radiator at
    # 2856 K; D65 (0.31272, 0.32903) has a CCT of about 6504 K and Duv +0.0032 (Ohno, LEUKOS
    # 10(1), 2014).
    xy = np.array([[0.44758, 0.40745], [0.31272, 0.32903]], dtype=np.float32)
    result = specshade.xy_to_CCT(xy)
    assert result.shape == (2, 2) and result.dtype == np.float64
    assert result[0, 0] == pytest.approx(2856.0, abs=1.5) and abs(result[0, 1]) < 1e-4
    assert result[1, 0] == pytest.approx(6504.0, abs=2.0) and result[1, 1] == pytest.approx(0.0032, abs=1e-4)
    assert specshade.xy_to_CCT(xy[1], observer="cie1964-10")[0] != result[1, 0]
    with pytest.raises(ValueError, match="2 values on the last axis"):
        specshade.xy_to_CCT([0.3, 0.3, 0.4])


@pytest.fixture(scope="module")
def small_scene(tmp_path_factory):
    """The paper's metals under D65 and A at 48 x 30 pixels, as a file and as a dict."""
    with open(os.path.join(DATA, "scenes", "paper_metals_under_D65_and_A.json")) as f:
        scene = json.load(f)
    scene["image"]["width"], scene["image"]["height"] = 48, 30
    path = tmp_path_factory.mktemp("scene") / "metals.json"
    path.write_text(json.dumps(scene))
    return path, scene


@pytest.mark.parametrize("lights", ["white", "main", "actual"])
def test_compare_equals_the_cli(small_scene, tmp_path, lights):
    path, scene = small_scene
    run_cli("compare", str(path), "--report", str(tmp_path / "report"), "--json", str(tmp_path / "m.json"),
            "--lights", lights)
    expected = json.loads((tmp_path / "m.json").read_text())
    metrics = specshade.compare(str(path), lights=lights)
    assert metrics == expected
    assert metrics["rgb_lights"] == lights
    total = metrics["comparisons"]["spectral_vs_rgb"]
    assert total["pixels"] > 0
    if lights == "white":  # the lights' colours taken for white: the shortcut errs
        assert total["dE00"]["max"] > 1.0
    # A dict gives the same numbers; only the scene's name differs.
    from_dict = specshade.compare(scene, lights=lights)
    assert from_dict["scene"] == "<scene dict>"
    assert {k: v for k, v in from_dict.items() if k != "scene"} == {k: v for k, v in expected.items() if k != "scene"}


def test_compare_overrides_and_errors(small_scene):
    path, _ = small_scene
    small = specshade.compare(path, width=24, height=15)  # path-like
    assert small["comparisons"]["spectral_vs_rgb"]["pixels"] < specshade.compare(path)["comparisons"]["spectral_vs_rgb"]["pixels"]
    with pytest.raises(ValueError, match="unknown RGB light assumption 'grey'"):
        specshade.compare(path, lights="grey")
    with pytest.raises(ValueError, match="at least 1 pixel"):
        specshade.compare(path, width=0)


def test_weights_cache_is_keyed_by_every_setting(tmp_path):
    # spectra_to_XYZ keeps the weights of recent settings; a cached result must equal a fresh
    # one for every setting, including an illuminant given as (changed) values and more grids
    # than the cache holds.
    wavelengths, values, _ = specshade.dataset("colorchecker")
    first = specshade.spectra_to_XYZ(values, wavelengths)
    w_A, S_A = specshade.illuminant("A")
    under_A = specshade.spectra_to_XYZ(values, wavelengths, illuminant=(w_A, S_A))
    S_A = S_A.copy()
    S_A[S_A.size // 2:] *= 1.5  # the same wavelengths, other values
    changed = specshade.spectra_to_XYZ(values, wavelengths, illuminant=(w_A, S_A))
    assert not np.allclose(changed, under_A, rtol=1e-3)
    results = {}
    for k in range(40):  # more grids than the cache's 32 entries
        grid = wavelengths + 0.01 * k
        results[k] = specshade.spectra_to_XYZ(values, grid)
    assert not np.array_equal(results[1], results[0])
    np.testing.assert_array_equal(results[0], first)
    np.testing.assert_array_equal(specshade.spectra_to_XYZ(values, wavelengths + 0.01), results[1])
    np.testing.assert_array_equal(specshade.spectra_to_XYZ(values, wavelengths), first)
    # An empty illuminant name is an error, not the emissive weights; no wavelengths are an
    # error, not the computation grid's own.
    with pytest.raises(ValueError, match="illuminant"):
        specshade.spectra_to_XYZ(values, wavelengths, illuminant="")
    with pytest.raises(ValueError, match="at least one wavelength"):
        specshade.spectra_to_XYZ(np.ones((2, 85)), np.array([]))
