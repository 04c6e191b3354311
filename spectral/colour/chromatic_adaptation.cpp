#include "spectral/colour/chromatic_adaptation.hpp"

#include <Eigen/LU>

#include "spectral/errors.hpp"

namespace specshade {

namespace {

// Bradford: Lindbloom, "Chromatic Adaptation" (brucelindbloom.com, Eqn_ChromAdapt); Lam (1985).
Eigen::Matrix3d bradford() {
  Eigen::Matrix3d m;
  m << 0.8951, 0.2664, -0.1614,
      -0.7502, 1.7135, 0.0367,
       0.0389, -0.0685, 1.0296;
  return m;
}

// Von Kries: Hunt-Pointer-Estevez cone fundamentals normalised to D65, as tabulated by
// Lindbloom ("Chromatic Adaptation") and colour-science's CAT_VON_KRIES.
Eigen::Matrix3d von_kries() {
  Eigen::Matrix3d m;
  m << 0.40024, 0.70760, -0.08081,
      -0.22630, 1.16532, 0.04570,
       0.00000, 0.00000, 0.91822;
  return m;
}

// CAT02: CIE 159:2004, A colour appearance model for colour management systems: CIECAM02, M_CAT02.
Eigen::Matrix3d cat02() {
  Eigen::Matrix3d m;
  m << 0.7328, 0.4296, -0.1624,
      -0.7036, 1.6975, 0.0061,
       0.0030, 0.0136, 0.9834;
  return m;
}

}  // namespace

ChromaticAdaptation parse_chromatic_adaptation(std::string_view name) {
  if (name == "none") return ChromaticAdaptation::None;
  if (name == "xyz-scaling") return ChromaticAdaptation::XYZScaling;
  if (name == "von-kries") return ChromaticAdaptation::VonKries;
  if (name == "bradford") return ChromaticAdaptation::Bradford;
  if (name == "cat02") return ChromaticAdaptation::CAT02;
  throw InvalidArgument("unknown chromatic adaptation \"" + std::string(name) +
                        "\"; expected one of none, xyz-scaling, von-kries, bradford, cat02");
}

std::string to_string(ChromaticAdaptation method) {
  switch (method) {
    case ChromaticAdaptation::None: return "none";
    case ChromaticAdaptation::XYZScaling: return "xyz-scaling";
    case ChromaticAdaptation::VonKries: return "von-kries";
    case ChromaticAdaptation::Bradford: return "bradford";
    case ChromaticAdaptation::CAT02: return "cat02";
  }
  throw InvalidArgument("to_string: invalid ChromaticAdaptation value");
}

Eigen::Matrix3d chromatic_adaptation_cone_matrix(ChromaticAdaptation method) {
  switch (method) {
    case ChromaticAdaptation::None:
    case ChromaticAdaptation::XYZScaling: return Eigen::Matrix3d::Identity();
    case ChromaticAdaptation::VonKries: return von_kries();
    case ChromaticAdaptation::Bradford: return bradford();
    case ChromaticAdaptation::CAT02: return cat02();
  }
  throw InvalidArgument("chromatic_adaptation_cone_matrix: invalid ChromaticAdaptation value");
}

Eigen::Matrix3d chromatic_adaptation_matrix(const Eigen::Vector3d& source_white_XYZ,
                                            const Eigen::Vector3d& target_white_XYZ,
                                            ChromaticAdaptation method) {
  if (!source_white_XYZ.allFinite() || !target_white_XYZ.allFinite())
    throw InvalidArgument("chromatic_adaptation_matrix: non-finite white point XYZ");
  if (method == ChromaticAdaptation::None || source_white_XYZ == target_white_XYZ)
    return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d M = chromatic_adaptation_cone_matrix(method);
  const Eigen::Vector3d source_cone = M * source_white_XYZ;
  const Eigen::Vector3d target_cone = M * target_white_XYZ;
  if ((source_cone.array() == 0.0).any())
    throw InvalidArgument("chromatic_adaptation_matrix: a cone response of the source white is 0 (" +
                          to_string(method) + ")");
  const Eigen::Vector3d gain = target_cone.cwiseQuotient(source_cone);
  if (!gain.allFinite()) throw InvalidArgument("chromatic_adaptation_matrix: white points differ too much in scale");
  return M.inverse() * gain.asDiagonal() * M;
}

Eigen::Vector3d adapt(const Eigen::Vector3d& XYZ, const Eigen::Vector3d& source_white_XYZ,
                      const Eigen::Vector3d& target_white_XYZ, ChromaticAdaptation method) {
  if (!XYZ.allFinite()) throw InvalidArgument("adapt: non-finite XYZ");
  return chromatic_adaptation_matrix(source_white_XYZ, target_white_XYZ, method) * XYZ;
}

}  // namespace specshade
