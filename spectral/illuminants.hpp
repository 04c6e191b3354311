#pragma once
// Named illuminants: the CIE tables in data/, the equal-energy E, CIE daylight at any CCT
// and blackbodies.

#include <string>
#include <string_view>
#include <vector>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

// Resolves a name to its relative spectral power distribution:
//   A, C, D50, D55, D65, D75         CIE tables: A at 1 nm (ISO/CIE 11664-2 Table A.1); D50 and
//                                    D65 from their defining 5 nm values, interpolated linearly;
//                                    C, D55, D75 at 5 nm (CIE 015)
//   D50-1nm, D65-1nm                 the CIE's 1 nm tables as published (rounded to 6 digits)
//   E                                equal energy (100 everywhere)
//   F1 ... F12, FL3.1 ... FL3.15     CIE 015 fluorescent lamps, native 5 nm tables
//   F1-1nm ... FL3.15-1nm            the CIE's 1 nm versions (lines at their Hg wavelengths)
//   LED-B1 ... LED-V2                CIE 015:2018 LED illuminants, 1 nm
//   D<kelvin>  (4 or 5 digits)       CIE daylight of that CCT (D4000 ... D25000), computed
//   BB<kelvin>                       blackbody (Planckian radiator, CIE 015 c2), 100 at 560 nm
//   BB<kelvin>-CODATA                the same with CODATA 2018 hc/k for c2
// Names are read in any case (d65, led-b1, f2-1NM), and colour-science's FL1 ... FL12 name F1
// ... F12. Throws InvalidArgument listing the valid forms for an unknown name, with the
// nearest tabulated name when one is near (d56: did you mean 'D65'?).
SpectralDistribution illuminant(std::string_view name);

// The tabulated names (not the D<kelvin> and BB<kelvin> families).
std::vector<std::string> illuminant_names();

}  // namespace specshade
