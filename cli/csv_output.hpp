#pragma once
// Fields of the CSV the commands write (RFC 4180): numbers to 10 significant digits, text
// quoted when it holds a separator, a quote or a line break.

#include <string>

namespace specshade::cli {

std::string csv_number(double value);
std::string csv_field(const std::string& text);

}  // namespace specshade::cli
