#include "cli/csv_output.hpp"

#include <fmt/format.h>

namespace specshade::cli {

std::string csv_number(double value) { return fmt::format("{:.10g}", value); }

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

}  // namespace specshade::cli
