#include "spectral/cmfs.hpp"

#include <array>

#include "spectral/datasets.hpp"
#include "spectral/enum_names.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr std::array kObserverNames{EnumName<Observer>{Observer::CIE1931_2deg, "cie1931-2"},
                                    EnumName<Observer>{Observer::CIE1931_2deg, "2"},
                                    EnumName<Observer>{Observer::CIE1931_2deg, "cie1931"},
                                    EnumName<Observer>{Observer::CIE1931_2deg, "1931_2"},
                                    EnumName<Observer>{Observer::CIE1931_2deg, "cie1931_2"},
                                    EnumName<Observer>{Observer::CIE1931_2deg, "CIE 1931 2 Degree Standard Observer"},
                                    EnumName<Observer>{Observer::CIE1964_10deg, "cie1964-10"},
                                    EnumName<Observer>{Observer::CIE1964_10deg, "10"},
                                    EnumName<Observer>{Observer::CIE1964_10deg, "cie1964"},
                                    EnumName<Observer>{Observer::CIE1964_10deg, "1964_10"},
                                    EnumName<Observer>{Observer::CIE1964_10deg, "cie1964_10"},
                                    EnumName<Observer>{Observer::CIE1964_10deg, "CIE 1964 10 Degree Standard Observer"}};

}  // namespace

Observer parse_observer(std::string_view name) { return parse_enum(name, kObserverNames, "observer"); }

std::string to_string(Observer observer) { return enum_name(observer, kObserverNames); }

const MultiSpectralDistributions& cmfs_XYZ(Observer observer) {
  return observer == Observer::CIE1931_2deg ? dataset("cmfs/cie1931_xyz_2deg.csv").distributions
                                            : dataset("cmfs/cie1964_xyz_10deg.csv").distributions;
}

const MultiSpectralDistributions& cmfs_CIE1931_RGB() { return dataset("cmfs/cie1931_rgb_2deg.csv").distributions; }

const MultiSpectralDistributions& cmfs_Stiles_Burch_1955_RGB() {
  return dataset("cmfs/stiles_burch_1955_rgb_2deg.csv").distributions;
}

}  // namespace specshade
