"""specshade: spectral colorimetry from Python, computed by specshade's C++ library.

numpy arrays in and out; spectra and colours have their bands / components on the last axis
(colour-science's convention) and any leading shape, e.g. an image (H, W, bands) gives
(H, W, 3). Inputs are float32 or float64; a C-contiguous input is used in place, any other
(a slice, a transposed view) is copied once to C order first. Results are float64.
XYZ is on the scale of ``specshade colour``: the perfect diffuser has Y = 100.
Invalid input (wrong dtype or shape, NaN, negative wavelengths, an unknown name) raises
ValueError with the library's message. Loops over the data run without the GIL.

Example
-------
>>> import specshade
>>> wavelengths, values, labels = specshade.dataset("colorchecker")
>>> XYZ = specshade.spectra_to_XYZ(values, wavelengths)          # (24, 3), D65, CIE 1931 2°
>>> Lab = specshade.XYZ_to_Lab(XYZ)                               # white: D65
>>> specshade.delta_E(Lab[0], Lab[1])                             # CIEDE2000
"""

import json as _json
import os as _os

from . import _specshade

__all__ = [
    "spectra_to_XYZ",
    "XYZ_to_xy",
    "XYZ_to_Lab",
    "delta_E",
    "XYZ_to_RGB",
    "rgb_to_spectra",
    "illuminant",
    "illuminant_names",
    "dataset",
    "dataset_names",
    "render",
    "compare",
    "colour_rendering_index",
    "colour_fidelity_index",
    "xy_to_CCT",
    "SpectralImageReader",
    "read_spectral_image",
    "rows_per_strip",
    "spectral_image_to_XYZ",
]


def spectra_to_XYZ(values, wavelengths, illuminant="D65", observer="cie1931-2", method="astm-e308",
                   interval=None, range_nm=None):
    """CIE XYZ tristimulus values of reflectance (or transmittance) spectra.

    Parameters
    ----------
    values : numpy.ndarray, float32 or float64, shape (..., bands)
        Spectral reflectance factors (1 = the perfect diffuser), bands on the last axis.
        Copied once if not C-contiguous; float32 is widened to float64 in blocks.
    wavelengths : array_like, shape (bands,)
        The bands' wavelengths in nm, positive and strictly increasing (integers accepted).
        Spectra are interpolated onto the computation's grid as the library does for files:
        Sprague on uniform grids of >= 6 bands, else a cubic spline; constant extrapolation
        (CIE 167) outside their range.
    illuminant : str or (wavelengths_nm, values)
        A name of :func:`illuminant` ("D65", "A", "F2", "D5000", "BB3000", ...) or a relative
        spectral power distribution.
    observer : str
        "cie1931-2" (CIE 1931 2°) or "cie1964-10" (CIE 1964 10°).
    method : str
        "astm-e308" (ASTM E308-15; intervals 1, 5, 10, 20 nm) or "integration".
    interval : float, optional
        Computation interval in nm; default 5 nm (as ``specshade colour``).
    range_nm : (float, float), optional
        Computation range (start, end) in nm; default (360, 780) (as ``specshade colour``).

    Returns
    -------
    numpy.ndarray, float64, shape (..., 3)
        XYZ with the perfect diffuser under the illuminant at Y = 100.

    The weights of the last 32 settings (illuminant, observer, method, interval, range and
    wavelengths) are kept, so a call on one spectrum costs about 2 µs after the first.

    Example
    -------
    >>> w, R, labels = specshade.dataset("colorchecker")
    >>> specshade.spectra_to_XYZ(R[:1], w)       # dark skin under D65
    array([[11.147..., 10.072...,  6.804...]])
    """
    return _specshade.spectra_to_XYZ(values, wavelengths, illuminant, observer, method, interval,
                                     None if range_nm is None else tuple(range_nm))


def XYZ_to_xy(XYZ, black_xy=None):
    """CIE 1931 chromaticity coordinates xy of XYZ (any scale).

    XYZ: float32 or float64, shape (..., 3) (copied if not C-contiguous). black_xy: the
    chromaticity returned for XYZ = 0 (default D65, (0.3127, 0.3290)).
    Returns float64, shape (..., 2).

    Example
    -------
    >>> specshade.XYZ_to_xy(numpy.array([95.047, 100.0, 108.883]))
    array([0.3127..., 0.3290...])
    """
    return _specshade.XYZ_to_xy(XYZ, None if black_xy is None else tuple(black_xy))


def XYZ_to_Lab(XYZ, white=None):
    """CIE 1976 L*a*b* of XYZ relative to a white.

    XYZ: float32 or float64, shape (..., 3), on the scale of spectra_to_XYZ (Y = 100 for the
    perfect diffuser; copied if not C-contiguous). white: the reference white as chromaticity
    xy (2 values; its XYZ then has Y = 100) or as XYZ on the same scale as XYZ (3 values);
    default D65 xy (0.3127, 0.3290). Returns float64 (..., 3): L* in 0-100, a*, b*.

    Example
    -------
    >>> specshade.XYZ_to_Lab(numpy.array([20.0, 20.0, 20.0]), white=(100.0, 100.0, 100.0))
    array([51.837...,  0.,  0.])
    """
    return _specshade.XYZ_to_Lab(XYZ, white)


def delta_E(Lab1, Lab2, method="cie2000", textiles=False, l=2.0, c=1.0, k_L=1.0, k_C=1.0, k_H=1.0):
    """Colour difference ΔE between CIE 1976 L*a*b* colours, as ``specshade delta-e``.

    Parameters
    ----------
    Lab1, Lab2 : array_like, float32 or float64, shape (..., 3)
        L*a*b* colours (L* in 0-100), broadcast against each other (one reference against
        many colours). Lab1 is the reference (the standard) of the asymmetric formulas
        (cie1994, cmc).
    method : str
        "cie1976" (ΔE*ab, Euclidean), "cie1994" (ΔE*94, CIE 116-1995), "cie2000" (CIEDE2000,
        CIE 142-2001, as Sharma et al. 2005) or "cmc" (CMC l:c). Any case; spaces, hyphens
        and underscores are ignored, so colour-science's "CIE 2000" and "CMC" work too.
    textiles : bool
        cie1994 only: CIE 116's textiles factors (k_L = 2, K1 = 0.048, K2 = 0.014) instead
        of graphic arts (1, 0.045, 0.015). (colour-science's textiles=True for CIEDE2000 is
        k_L=2 here.)
    l, c : float
        cmc only: l:c, 2:1 (acceptability, the default) or 1:1 (perceptibility); > 0.
        ``specshade delta-e --cmc l:c``.
    k_L, k_C, k_H : float
        cie2000 only: the parametric factors, > 0 (``--kl``, ``--kc``, ``--kh``).

    Returns
    -------
    numpy.ndarray, float64, of the broadcast leading shape
        ΔE in the formula's units (a 0-d array for two single colours).

    Example
    -------
    >>> specshade.delta_E([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485])   # Sharma pair 1
    array(2.0424...)
    >>> specshade.delta_E([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], "cmc", l=1, c=1)
    """
    return _specshade.delta_E(Lab1, Lab2, method, bool(textiles), float(l), float(c), float(k_L), float(k_C),
                              float(k_H))


def XYZ_to_RGB(XYZ, space="srgb", illuminant_white=None, adaptation="bradford"):
    """Linear RGB of XYZ in an RGB colour space.

    XYZ: float32 or float64, shape (..., 3), on the scale of spectra_to_XYZ (the perfect
    diffuser at Y = 100). space: "srgb", "rec709", "display-p3", "rec2020", "acescg",
    "aces2065-1", "cie-rgb" or "xyz". illuminant_white: None (no adaptation), or the white
    of the light the XYZ were taken under (xy, or XYZ) to adapt from it to the space's white
    by adaptation ("bradford", "cat02", "von-kries", "xyz-scaling", "none"). Returns float64
    (..., 3), linear, relative to Y = 1 (white is (1, 1, 1)), not clipped.

    Example
    -------
    >>> specshade.XYZ_to_RGB([95.047, 100.0, 108.883])       # D65's white in sRGB
    array([1.000..., 1.000..., 0.999...])
    """
    return _specshade.XYZ_to_RGB(XYZ, space, illuminant_white, adaptation)


def rgb_to_spectra(rgb, space="srgb", method="jakob2019"):
    """Reflectance spectra for linear RGB colours (spectral upsampling).

    rgb: float32 or float64, shape (..., 3), linear in space ("srgb", "display-p3", "rec2020",
    "acescg"), each component in [0, 1]. method: "jakob2019" (Jakob & Hanika 2019, table and
    Newton refinement: the spectrum's RGB under the space's white equals rgb to max ΔE00
    ~1e-6 over the sRGB cube), "mallett2019" (sRGB only) or "smits1999" (sRGB only).
    Returns (wavelengths, values): wavelengths (471,) in nm, 360-830 at 1 nm, and values
    (..., 471) in [0, 1].

    Example
    -------
    >>> wavelengths, R = specshade.rgb_to_spectra([0.8, 0.2, 0.1])
    >>> R.shape
    (471,)
    """
    return _specshade.rgb_to_spectra(rgb, space, method)


def illuminant(name):
    """Relative spectral power distribution of a named illuminant.

    name: "A", "C", "D50", "D65", "E", "F1".."F12", "FL3.1".., "LED-B1".., "D<kelvin>",
    "BB<kelvin>", ... (any case; :func:`illuminant_names` lists the tabulated ones).
    Returns (wavelengths in nm, values), two float64 arrays of shape (n,).

    Example
    -------
    >>> w, S = specshade.illuminant("D65")
    """
    return _specshade.illuminant(name)


def illuminant_names():
    """The tabulated illuminant names (not the D<kelvin> and BB<kelvin> families)."""
    return _specshade.illuminant_names()


def dataset(name):
    """A dataset shipped with specshade.

    name: a built-in sample set ("colorchecker" (BabelColor average), "colorchecker-ohta",
    "cri-tcs", "cie224-ces") or a data path of :func:`dataset_names`
    ("cmfs/cie1931_xyz_2deg.csv", ...). Returns (wavelengths in nm (n,), values
    (samples, n) float64 with bands on the last axis, labels: list of str).

    Example
    -------
    >>> w, R, labels = specshade.dataset("colorchecker")
    >>> R.shape, labels[0]
    ((24, 36), 'dark_skin')
    """
    return _specshade.dataset(name)


def dataset_names():
    """Names accepted by :func:`dataset`: the built-in sample sets, then the data paths."""
    return _specshade.dataset_names()


def render(scene, path="exact", width=None, height=None):
    """Render a scene as ``specshade render`` does, into an array.

    scene: a scene file (str or path-like; shading/SCENES.md describes the JSON format; file
    names inside it resolve against its folder) or a dict in the same format (file names then
    resolve against the working directory). path: "exact" (the 1 nm spectral answer from
    per-scene integrals), "spectral", "rgb" (the paper's shortcut) or "auto". width, height:
    override the scene's frame size in pixels (the view keeps its width in scene units).
    Returns the linear CIE 1931 RGB image, float32 of shape (height, width, 3), top row first.

    Example
    -------
    >>> img = specshade.render("data/scenes/paper_colours_under_A.json", width=128, height=80)
    >>> img.shape
    (80, 128, 3)
    """
    if isinstance(scene, dict):
        return _specshade.render(_json.dumps(scene), True, path, width, height)
    return _specshade.render(_os.fspath(scene), False, path, width, height)


def compare(scene, lights="white", width=None, height=None):
    """The metrics of ``specshade compare``: what the paper's RGB shortcut costs on a scene.

    The scene is rendered on the spectral path (the reference), on the RGB shortcut under the
    light assumption, and on the RGB path with every light's own spectrum; CIEDE2000 between
    them pixel by pixel, absolute (both renders' CIELAB relative to the display white E) and
    adapted (each relative to the white of what it renders).

    Parameters
    ----------
    scene : str, path-like or dict
        A scene file (shading/SCENES.md; file names inside resolve against its folder) or a
        dict in the same format (file names resolve against the working directory).
    lights : str
        The shortcut's light assumption: "white" (the paper's), "main" or "actual"
        (``--lights``).
    width, height : int, optional
        Override the scene's frame size in pixels (the view keeps its width in scene units).

    Returns
    -------
    dict
        The JSON of ``specshade compare SCENE --report DIR --json FILE`` as Python objects,
        equal to it number for number: "scene" (the file name as given, "<scene dict>" for a
        dict), "rgb_lights", "comparisons" with "spectral_vs_rgb", "light_assumption" and
        "spectral_products", each holding the absolute ΔE00 statistics over the covered pixels
        ("dE00": {"mean", "median", "p95", "max"}, "pixels", "pixels_above_1",
        "share_above_1"), "reference_white_XYZ", "test_white_XYZ", "per_object",
        "reference", "test" and the same under "adapted"; and "approximations" (each
        {"name", "description"}: which λ-dependent factor the shortcut gets wrong).

    Example
    -------
    >>> m = specshade.compare("data/scenes/paper_metals_under_D65_and_A.json", width=128, height=80)
    >>> m["comparisons"]["spectral_vs_rgb"]["dE00"]["mean"]           # ΔE00, absolute
    """
    if isinstance(scene, dict):
        text = _specshade.compare(_json.dumps(scene), True, lights, width, height)
    else:
        text = _specshade.compare(_os.fspath(scene), False, lights, width, height)
    return _json.loads(text)


def colour_rendering_index(wavelengths, values=None, interval=5):
    """CIE 13.3-1995 colour rendering index of a light source, as ``specshade light``.

    Parameters
    ----------
    wavelengths : array_like (n,) or str
        The SPD's wavelengths in nm (positive, increasing; any numeric dtype), or an illuminant
        name of :func:`illuminant` ("F2", "LED-B3", ...) with values omitted: the name is read
        as ``specshade light NAME`` reads it (with its table's own interpolation, linear for
        the CIE F series), arrays as ``specshade light FILE`` reads a column (Sprague on
        uniform grids of >= 6 points, else a cubic spline). The SPD must span 380-780 nm and
        be non-negative there; its scale does not matter.
    values : array_like (n,), optional
        Spectral power at the wavelengths.
    interval : float
        Summation interval in nm: 5 (CIE 13.3, the default) or 1.

    Returns
    -------
    dict
        "Ra" (mean of R1-R8), "R" (float64 (14,): R1-R14), "delta_E" ((14,): the CIE 1964
        U*V*W* differences of TCS01-TCS14), "CCT" (K) and "Duv" (CIE 1960 uv distance from
        the Planckian locus, positive above it as in ANSI C78.377) of the source (CIE 1931
        2°), "reference" ("Planckian 4224.5 K" below 5000 K, else "CIE daylight ..."), "DC"
        (uv distance to the reference) and "DC_within_tolerance" (DC < 5.4e-3, CIE 13.3's
        condition for Ra to be meaningful; not enforced), "interval_nm", "method" (standard,
        grid, interpolation) and "name". colour-science's ``colour_rendering_index(sd)``
        returns the "Ra" alone.

    Example
    -------
    >>> specshade.colour_rendering_index("F2")["Ra"]                 # CIE 015:2018 Table 10.1: 64
    64.157...
    >>> w, S = specshade.illuminant("LED-B3")
    >>> cri = specshade.colour_rendering_index(w, S)
    >>> cri["R"][8]                                                  # R9, saturated red
    """
    return _specshade.colour_rendering_index(wavelengths, values, float(interval))


def colour_fidelity_index(wavelengths, values=None, interval=1):
    """CIE 224:2017 colour fidelity index R_f (= ANSI/IES TM-30-20 R_f) and TM-30's gamut index R_g.

    Parameters
    ----------
    wavelengths, values : as for :func:`colour_rendering_index`
        An SPD spanning 380-780 nm, or an illuminant name with values omitted.
    interval : float
        Summation interval in nm: 1 (CIE 224, the default; the SPD interpolated to 1 nm) or 5.

    Returns
    -------
    dict
        "R_f", "R_g", "R_f_i" (float64 (99,): the special indices of CES01-CES99),
        "delta_E_i" ((99,): their CAM02-UCS ΔE'), "hue_bins" (TM-30's 16 bins of 22.5° of
        reference hue: "sample_count" (int (16,)), "ab_test" and "ab_reference" ((16, 2): the
        bins' mean CAM02-UCS a', b'), "R_f" (local fidelity R_f,hj), "R_cs_percent" (local
        chroma shift R_cs,hj, %) and "R_hs" (local hue shift R_hs,hj), each (16,)), "CCT" (K)
        and "Duv" (CIE 1931 2°), "reference" and "reference_daylight_fraction" (0 Planckian
        below 4000 K, 1 CIE daylight above 5000 K, the CIE 224 mixture between),
        "interval_nm", "method" and "name".

    Example
    -------
    >>> cfi = specshade.colour_fidelity_index("F2")
    >>> round(cfi["R_f"]), round(cfi["R_g"])                         # TM-30-18 spreadsheet: 70, 86
    (70, 86)
    """
    return _specshade.colour_fidelity_index(wavelengths, values, float(interval))


def xy_to_CCT(xy, observer="cie1931-2"):
    """Correlated colour temperature and Duv of CIE 1931 chromaticities.

    The temperature of the blackbody nearest in the CIE 1960 UCS (u, v) diagram (CIE 015:2018
    §9.5), found by direct minimisation against a Planckian locus integrated from the
    observer's colour-matching functions (c2 = 1.4388e-2 m·K), within 1000-100000 K (clamped
    to the ends outside); what ``specshade light`` reports as CCT_K and Duv.

    xy: float32 or float64, shape (..., 2). observer: "cie1931-2" or "cie1964-10".
    Returns float64 (..., 2): CCT in K and Duv (signed uv distance, positive above the locus
    as in ANSI C78.377). colour-science's ``xy_to_CCT`` returns the CCT alone (its
    ``uv_to_CCT(..., method="Ohno 2013")`` both).

    Example
    -------
    >>> specshade.xy_to_CCT([0.31271, 0.32902])                      # D65: 6504 K, +0.0032
    array([6.50...e+03, 3.2...e-03])
    """
    return _specshade.xy_to_CCT(xy, observer)


SpectralImageReader = _specshade.SpectralImageReader
SpectralImageReader.__doc__ = """A spectral image file, read by rows.

SpectralImageReader(path): path is an ENVI header (.hdr, or the data file with its header
beside it: BSQ, BIL or BIP; data types 1-5 and 12-15; either byte order; wavelengths in nm or
µm; reflectance scale factor and header offset applied) or a spectral OpenEXR file (the Fichet
et al. 2021 layout that ``specshade render --spectral-exr`` writes). Opening reads the header only
(a spectral OpenEXR file is decoded whole, once).

Attributes: width, height, bands (ints), wavelengths (float64 (bands,), nm, increasing),
description (e.g. "ENVI bsq float32"), path, rows_per_strip (the rows of a block of about
16 MB of float32 values: see :func:`rows_per_strip`). read_rows(y0, y1) returns rows y0 <= y < y1 as
float32 (y1 - y0, width, bands), converted from the file's type without the GIL; it may be
called from several threads (one read at a time per reader). Errors (a malformed header, a
truncated data file, NaN or infinite values) raise ValueError or RuntimeError naming the file.

Example
-------
>>> reader = specshade.SpectralImageReader("cube.hdr")
>>> top = reader.read_rows(0, 16)                 # (16, width, bands)
"""

def rows_per_strip(width, height, bands):
    """The rows of a block of about 4 Mi values (16 MB of float32) of an image.

    rows_per_strip(width, height, bands): at least 1, at most height. The block in which
    ``specshade image``, :func:`spectral_image_to_XYZ` and ``specshade.dask`` (its default chunks)
    read and convert a cube: memory stays small whatever the cube's size.

    Example
    -------
    >>> specshade.rows_per_strip(1024, 1024, 31)
    132
    """
    return _specshade.rows_per_strip(width, height, bands)


def read_spectral_image(path):
    """The whole spectral image of a file: (wavelengths, values).

    path: as for :class:`SpectralImageReader` (ENVI or spectral OpenEXR). Returns wavelengths
    float64 (bands,) in nm and values float32 (height, width, bands), top row first, as
    Spectral Python's ``open_image(path).load()`` gives for ENVI (there float32 or float64 by
    file type; here always float32, the reflectance scale factor applied). For an image too
    large for memory, read rows with :class:`SpectralImageReader` or use
    :func:`spectral_image_to_XYZ`.

    Example
    -------
    >>> wavelengths, cube = specshade.read_spectral_image("cube.hdr")
    """
    return _specshade.read_spectral_image(path)


def spectral_image_to_XYZ(path, illuminant="D65", observer="cie1931-2", method="astm-e308", interval=None,
                          range_nm=None, rows_per_block=None):
    """CIE XYZ of every pixel of a spectral image file, read a block of rows at a time.

    path: as for :class:`SpectralImageReader`. The other arguments are those of
    :func:`spectra_to_XYZ`, and the result is exactly ``spectra_to_XYZ(values, wavelengths, ...)``
    of the file's values (float64 (height, width, 3), Y = 100 for the perfect diffuser), but
    only one block of rows (about 16 MB of float32 values unless rows_per_block is given) and
    the result are in memory at a time. ``specshade image`` computes the same colours in float
    (EXR output); they agree to ~1e-6 relative.

    Example
    -------
    >>> XYZ = specshade.spectral_image_to_XYZ("cube.hdr", illuminant="D50")   # (H, W, 3)
    """
    import numpy as _np

    reader = SpectralImageReader(path)
    if rows_per_block is None:
        rows_per_block = reader.rows_per_strip
    if rows_per_block < 1:
        raise ValueError(f"rows_per_block: expected at least 1, got {rows_per_block}")
    XYZ = _np.empty((reader.height, reader.width, 3), dtype=_np.float64)
    wavelengths = reader.wavelengths
    for y0 in range(0, reader.height, rows_per_block):
        y1 = min(reader.height, y0 + rows_per_block)
        XYZ[y0:y1] = spectra_to_XYZ(reader.read_rows(y0, y1), wavelengths, illuminant, observer, method, interval,
                                    range_nm)
    return XYZ
