#!/usr/bin/env python3
"""Bring the published tables of ../shared/data into specshade's dataset format.

Run once by a maintainer (python3, standard library only):

    python3 data/import_shared_data.py ../shared/data

specshade's format is the CSV the engine reads for users' files too: `# key: value`
comment lines (title, kind, source, citation, licence, interpolation, extrapolation)
followed by a header `wavelength_nm,<column>...` and numeric rows. Values are copied
character for character; nothing is resampled or renormalised.
"""
import pathlib
import sys

CIE = "CC BY-SA 4.0, (c) CIE Vienna (https://creativecommons.org/licenses/by-sa/4.0/)"
CS = "BSD-3-Clause, colour-science developers (github.com/colour-science/colour @ 9d743142ed97a5cfae347b559aca14c43464eb70)"
RII = "CC0 1.0, refractiveindex.info database (github.com/polyanskiy/refractiveindex.info-database @ ff11b5897ef0754b15d939d921eb6c745693cbd1)"
MTS = "BSD-3-Clause, Mitsuba 3 data (github.com/mitsuba-renderer/mitsuba-data @ 01100fa9b0b154492061a92404f26dcd7b784dbb); values from the luxpop.com database / Palik"
PBRT = "Apache-2.0, pbrt-v4 (github.com/mmp/pbrt-v4 @ 5f7a606806a4ac7b939131ded9d7a30ebd02416e, src/pbrt/util/spectrum.cpp)"

JC72 = "P. B. Johnson and R. W. Christy, Optical constants of the noble metals, Phys. Rev. B 6, 4370 (1972)"
JC74 = "P. B. Johnson and R. W. Christy, Optical constants of transition metals: Ti, V, Cr, Mn, Fe, Co, Ni, and Pd, Phys. Rev. B 9, 5056 (1974)"
MCPEAK = "K. M. McPeak et al., Plasmonic films can easily be better: rules and recipes, ACS Photonics 2, 326 (2015)"

# (source file, destination, kind, title, citation, licence, interpolation, extrapolation)
TABLES = [
    ("cie1931_xyz_2deg.csv", "cmfs/cie1931_xyz_2deg.csv", "cmfs",
     "CIE 1931 2 degree standard colorimetric observer, xbar ybar zbar",
     "ISO/CIE 11664-1:2019, CIE 018:2019 Table 6, CIE dataset DOI 10.25039/CIE.DS.xvudnb9b; via colour-science DATA_CMFS_STANDARD_OBSERVER (identical to the official CIE CSV to 5e-13)",
     CIE + "; " + CS, "sprague", "zero"),
    ("cie1964_xyz_10deg.csv", "cmfs/cie1964_xyz_10deg.csv", "cmfs",
     "CIE 1964 10 degree standard colorimetric observer, xbar10 ybar10 zbar10",
     "ISO/CIE 11664-1:2019 Table 2, CIE dataset DOI 10.25039/CIE.DS.sqksu2n5 (blank zbar10 at 560-830 nm written as 0); via colour-science",
     CIE + "; " + CS, "sprague", "zero"),
    ("cie1931_rgb_2deg.csv", "cmfs/cie1931_rgb_2deg.csv", "cmfs",
     "CIE 1931 RGB colour-matching functions rbar gbar bbar (Wright & Guild), primaries 700.0 / 546.1 / 435.8 nm, equal-energy white",
     "CIE 1931; values as recomputed by A. D. Broadbent (2009), Calculation from the original experimental data of the CIE 1931 RGB standard observer spectral chromaticity co-ordinates and color matching functions; via colour-science DATA_CMFS_RGB",
     CS, "sprague", "zero"),
    ("stiles_burch_1955_rgb_2deg.csv", "cmfs/stiles_burch_1955_rgb_2deg.csv", "cmfs",
     "Stiles & Burch (1955) 2 degree RGB colour-matching functions, primaries 645.16 / 526.32 / 444.44 nm",
     "W. S. Stiles and J. M. Burch (1955), via CVRL (cvrl.org) and colour-science DATA_CMFS_RGB",
     CS, "sprague", "zero"),
    ("stiles_burch_1959_rgb_10deg.csv", "cmfs/stiles_burch_1959_rgb_10deg.csv", "cmfs",
     "Stiles & Burch (1959) 10 degree RGB colour-matching functions",
     "W. S. Stiles and J. M. Burch (1959), via CVRL (cvrl.org) and colour-science DATA_CMFS_RGB",
     CS, "sprague", "zero"),
    ("illuminant_A.csv", "illuminants/cie_a.csv", "illuminant",
     "CIE standard illuminant A (Planckian radiator, about 2856 K), S(560 nm) = 100",
     "ISO/CIE 11664-2:2022 Table A.1, CIE dataset DOI 10.25039/CIE.DS.8jsxjrsn (CIE_std_illum_A_1nm.csv, MD5 verified)",
     CIE, "sprague", "constant"),
    ("illuminant_D65.csv", "illuminants/cie_d65.csv", "illuminant",
     "CIE standard illuminant D65, S(560 nm) = 100",
     "ISO/CIE 11664-2:2022 Table B.1, CIE dataset DOI 10.25039/CIE.DS.hjfjmt59 (CIE_std_illum_D65.csv, MD5 verified)",
     CIE, "linear", "constant"),
    ("illuminant_D50.csv", "illuminants/cie_d50.csv", "illuminant",
     "CIE standard illuminant D50, S(560 nm) = 100",
     "ISO/CIE 11664-2:2022 Table B.1, CIE dataset DOI 10.25039/CIE.DS.etgmuqt5 (CIE_std_illum_D50.csv, MD5 verified)",
     CIE, "linear", "constant"),
    ("illuminant_C.csv", "illuminants/cie_c.csv", "illuminant",
     "CIE illuminant C (obsolete average daylight, about 6774 K), as tabulated (105.3 at 560 nm)",
     "CIE 015:2018; via colour-science DATA_ILLUMINANTS_CIE['C']",
     CIE + "; " + CS, "linear", "constant"),
    ("illuminant_D55.csv", "illuminants/cie_d55.csv", "illuminant",
     "CIE illuminant D55, S(560 nm) = 100",
     "CIE 015:2018; via colour-science DATA_ILLUMINANTS_CIE['D55']",
     CIE + "; " + CS, "linear", "constant"),
    ("illuminant_D75.csv", "illuminants/cie_d75.csv", "illuminant",
     "CIE illuminant D75, S(560 nm) = 100",
     "CIE 015:2018; via colour-science DATA_ILLUMINANTS_CIE['D75']",
     CIE + "; " + CS, "linear", "constant"),
    ("fluorescent_F.csv", "illuminants/cie_f_5nm.csv", "illuminant",
     "CIE illuminants F1-F12 (FL1-FL12), typical fluorescent lamps, 5 nm native tabulation (mercury lines folded into 5 nm bins)",
     "CIE 015:2018 Tables 10.1-10.3; via colour-science DATA_ILLUMINANTS_CIE['FL1'..'FL12'] (columns renamed F1-F12)",
     CIE + "; " + CS, "linear", "constant"),
    ("fluorescent_FL3.csv", "illuminants/cie_fl3_5nm.csv", "illuminant",
     "CIE illuminants FL3.1-FL3.15, fluorescent lamps, 5 nm",
     "CIE 015:2018 fluorescent-lamp tables; via colour-science DATA_ILLUMINANTS_CIE['FL3.1'..'FL3.15']",
     CIE + "; " + CS, "linear", "constant"),
    ("fluorescent_F_1nm.csv", "illuminants/cie_fl_1nm.csv", "illuminant",
     "CIE fluorescent illuminants FL1-FL12 and FL3.1-FL3.15 at 1 nm (CIE 'approximated': lines at their Hg wavelengths, linear between)",
     "CIE 015:2018 Tables 10.1-10.3, CIE dataset DOI 10.25039/CIE.DS.54hy6srn (CIE_illum_FLs_1nm.csv, MD5 verified)",
     CIE, "linear", "constant"),
    ("led_cie2018.csv", "illuminants/cie_led_1nm.csv", "illuminant",
     "CIE LED illuminants LED-B1..B5, BH1, RGB1, V1, V2 at 1 nm",
     "CIE 015:2018 Tables 12.1/12.2, CIE dataset DOI 10.25039/CIE.DS.dhcw57sd (CIE_illum_LEDs_1nm.csv, MD5 verified)",
     CIE, "linear", "constant"),
    ("cie_daylight_components.csv", "illuminants/cie_daylight_components.csv", "daylight-basis",
     "CIE daylight basis functions S0 S1 S2",
     "CIE 015:2018 Table 6, CIE dataset DOI 10.25039/CIE.DS.w7zunnny; via colour-science DATA_BASIS_FUNCTIONS_CIE_ILLUMINANT_D_SERIES",
     CIE + "; " + CS, "linear", "constant"),
    ("colorchecker_babelcolor_avg.csv", "reflectances/colorchecker_babelcolor_avg.csv", "reflectance",
     "X-Rite ColorChecker Classic, spectral reflectance factor averaged over 30 charts (BabelColor)",
     "D. Pascale (2012), ColorChecker RGB and spectra, BabelColor; via colour-science DATA_BABELCOLOR_AVERAGE",
     "Copyright (C) 2004-2012 Danny Pascale (www.babelcolor.com); used by permission; " + CS, "sprague", "constant"),
    ("colorchecker_ohta.csv", "reflectances/colorchecker_ohta.csv", "reflectance",
     "ColorChecker reflectances measured by N. Ohta (same data as ISO 17321-1:2012)",
     "N. Ohta (1997), The Basis of Color Reproduction Engineering; via colour-science DATA_COLORCHECKER_N_OHTA",
     CS, "sprague", "constant"),
    ("cri_tcs.csv", "reflectances/cie_cri_tcs.csv", "reflectance",
     "CIE test colour samples TCS01-TCS14 for the colour rendering index",
     "CIE 013.3-1995 Tables 1 and 2, CIE dataset DOI 10.25039/CIE.DS.wuiuu9cz; via colour-science DATA_TCS",
     CIE + "; " + CS, "sprague", "constant"),
    ("cie224_2017_ces_5nm.csv", "reflectances/cie224_2017_ces_5nm.csv", "reflectance",
     "CIE 224:2017 colour evaluation samples CES01-CES99 (also ANSI/IES TM-30-20), spectral radiance factors, 5 nm",
     "CIE 224:2017 CIE 2017 Colour Fidelity Index for accurate scientific use; ANSI/IES TM-30-20; via colour-science colour/quality/datasets/tcs_cfi2017_5_nm.csv.gz (columns CES01-CES99 in file order = colour-science TCS0-TCS98)",
     CS + "; data originally published by the CIE and the IES", "sprague", "constant"),
    ("cie224_2017_ces_1nm.csv", "reflectances/cie224_2017_ces_1nm.csv", "reflectance",
     "CIE 224:2017 colour evaluation samples CES01-CES99 (also ANSI/IES TM-30-20), spectral radiance factors, 1 nm (the computation grid of CIE 224)",
     "CIE 224:2017 CIE 2017 Colour Fidelity Index for accurate scientific use; ANSI/IES TM-30-20; via colour-science colour/quality/datasets/tcs_cfi2017_1_nm.csv.gz (columns CES01-CES99 in file order = colour-science TCS0-TCS98)",
     CS + "; data originally published by the CIE and the IES", "linear", "constant"),
    ("mallett2019_srgb_basis.csv", "upsampling/mallett2019_srgb_basis.csv", "reflectance",
     "Mallett & Yuksel (2019) sRGB basis reflectances red, green, blue (any linear sRGB c in [0,1]^3 is c_r red + c_g green + c_b blue; the three sum to 1), 5 nm",
     "I. Mallett and C. Yuksel (2019), Spectral Primary Decomposition for Rendering with sRGB Reflectance, EGSR 2019 (DL-only/industry track), doi:10.2312/SR.20191216; via colour-science DATA_BASIS_FUNCTIONS_sRGB_MALLETT2019",
     CS + "; values published by the paper's authors", "linear", "constant"),
    ("smits1999_basis.csv", "upsampling/smits1999_basis.csv", "reflectance",
     "Smits (1999) RGB-to-spectrum basis spectra white, cyan, magenta, yellow, red, green, blue on 10 bins over 380-720 nm (bin centres as in colour-science)",
     "B. Smits (1999), An RGB-to-spectrum conversion for reflectances, Journal of Graphics Tools 4(4), 11-22; via colour-science DATA_SMITS1999",
     CS + "; values published by the paper's author", "linear", "constant"),
]

METALS = [
    ("Ag.csv", "Ag", "silver", JC72, RII), ("Au.csv", "Au", "gold", JC72, RII),
    ("Cu.csv", "Cu", "copper", JC72, RII), ("Al.csv", "Al", "aluminium", MCPEAK + ", 150 A/s template-stripped", RII),
    ("Cr.csv", "Cr", "chromium", JC74, RII), ("Fe.csv", "Fe", "iron", JC74, RII),
    ("Ti.csv", "Ti", "titanium", JC74, RII), ("Ni.csv", "Ni", "nickel", JC74, RII),
    ("Co.csv", "Co", "cobalt", JC74, RII), ("Pd.csv", "Pd", "palladium", JC74, RII),
    ("V.csv", "V", "vanadium", JC74, RII),
    ("Pt.csv", "Pt", "platinum", "A. Tselin et al., Exploring the dielectric function of platinum, Phys. Rev. B 110, 195130 (2024)", RII),
    ("W.csv", "W", "tungsten", "J. H. Weaver, C. G. Olson, D. W. Lynch, Optical properties of crystalline tungsten, Phys. Rev. B 12, 1293 (1975) (points extracted from a figure; one duplicated row at 77.55 nm dropped)", RII),
]
for el in ("Ag", "Au", "Cu"):
    METALS.append((f"mcpeak2015/{el}.csv", f"mcpeak2015/{el}", el, MCPEAK, RII))
for el in ("Ag", "Al", "Au", "Cu", "Cr", "W", "Cu_palik", "Ni_palik"):
    METALS.append((f"mitsuba3/{el}.csv", f"mitsuba3/{el}", el, "Mitsuba 3 conductor preset ior/" + el + ".eta.spd / .k.spd (luxpop.com; Palik, Handbook of Optical Constants of Solids)", MTS))
for el in ("Ag", "Al", "Au", "Cu", "CuZn"):
    METALS.append((f"pbrt_v4/{el}.csv", f"pbrt_v4/{el}", el, "pbrt-v4 named spectra metal-" + el + "-eta / metal-" + el + "-k", PBRT))


def write(dst: pathlib.Path, meta: list[tuple[str, str]], body: str) -> None:
    dst.parent.mkdir(parents=True, exist_ok=True)
    header = "".join(f"# {k}: {v}\n" for k, v in meta)
    tmp = dst.with_suffix(".tmp")
    tmp.write_text(header + body)
    tmp.replace(dst)


def main() -> None:
    src = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "../shared/data")
    out = pathlib.Path(__file__).resolve().parent
    for name, dst, kind, title, citation, licence, interp, extrap in TABLES:
        write(out / dst, [("title", title), ("kind", kind), ("citation", citation),
                          ("licence", licence), ("interpolation", interp), ("extrapolation", extrap)],
              (src / name).read_text())
    for name, key, element, citation, licence in METALS:
        write(out / "metals" / name, [("title", f"complex refractive index n + ik of {element} ({key})"),
                                       ("kind", "complex-ior"), ("citation", citation), ("licence", licence),
                                       ("interpolation", "cubic-spline"), ("extrapolation", "constant")],
              (src / "metals_nk" / name).read_text())


if __name__ == "__main__":
    main()
