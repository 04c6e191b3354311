#pragma once
// The names of an enum's values on the command line, in scene files and in data headers: one
// table per enum, read both ways. A value may have several entries (aliases); its first entry
// is its name, the one printed and listed in errors.

#include <array>
#include <string>
#include <string_view>

#include <vector>

#include "spectral/errors.hpp"
#include "spectral/nearest_name.hpp"

namespace specshade {

template <class Enum>
struct EnumName {
  Enum value;
  std::string_view name;
};

// "a, b or c": the canonical names, each value once, in the table's order.
template <class Enum, std::size_t N>
std::string enum_name_list(const std::array<EnumName<Enum>, N>& names) {
  auto first_of_its_value = [&names](std::size_t i) {  // no earlier entry names this value
    for (std::size_t j = 0; j < i; ++j)
      if (names[j].value == names[i].value) return false;
    return true;
  };
  std::size_t canonical = 0;
  for (std::size_t i = 0; i < N; ++i) canonical += first_of_its_value(i) ? 1 : 0;
  std::string out;
  std::size_t listed = 0;
  for (std::size_t i = 0; i < N; ++i) {
    if (!first_of_its_value(i)) continue;
    if (listed > 0) out.append(listed + 1 == canonical ? " or " : ", ");
    out.append(names[i].name);
    ++listed;
  }
  return out;
}

// The value named `name`, in any case. Throws InvalidArgument "unknown <what> '<name>' (did you
// mean 'b'?) (expected a, b or c)", the first parenthesis when a name is near (nearest_name.hpp).
template <class Enum, std::size_t N>
Enum parse_enum(std::string_view name, const std::array<EnumName<Enum>, N>& names, std::string_view what) {
  for (const EnumName<Enum>& entry : names)
    if (equals_ignoring_case(entry.name, name)) return entry.value;
  std::vector<std::string> known;
  for (const EnumName<Enum>& entry : names) known.emplace_back(entry.name);
  std::string message("unknown ");
  message.append(what).append(" '").append(name).append("'").append(did_you_mean(name, known));
  message.append(" (expected ").append(enum_name_list(names)).append(")");
  throw InvalidArgument(message);
}

// The name of `value`: its first entry. Throws InvalidArgument for a value not in the table
// (a cast from an integer out of range).
template <class Enum, std::size_t N>
std::string enum_name(Enum value, const std::array<EnumName<Enum>, N>& names) {
  for (const EnumName<Enum>& entry : names)
    if (entry.value == value) return std::string(entry.name);
  throw InvalidArgument("no name for enum value " + std::to_string(static_cast<long long>(value)));
}

}  // namespace specshade
