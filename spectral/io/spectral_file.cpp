#include "spectral/io/spectral_file.hpp"


#include "spectral/ascii_case.hpp"
#include "spectral/io/cgats_reader.hpp"
#include "spectral/io/csv_reader.hpp"
#include "spectral/io/cxf_reader.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

// The first whitespace-separated word of a line.
std::string_view first_word(std::string_view line) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  std::size_t begin = 0;
  while (begin < line.size() && is_space(line[begin])) ++begin;
  std::size_t end = begin;
  while (end < line.size() && !is_space(line[end])) ++end;
  return line.substr(begin, end - begin);
}

// CGATS.17 structure keywords (ISO 28178 clause 5) at the start of a line, or a first line
// naming CGATS.
bool looks_like_cgats(std::string_view text) {
  text = without_utf8_bom(text);
  bool first = true;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    const std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    const std::string_view word = first_word(line);
    if (word.empty() || word.front() == '#') continue;
    if (first && word.substr(0, 5) == "CGATS") return true;
    first = false;
    for (std::string_view keyword :
         {"BEGIN_DATA_FORMAT", "END_DATA_FORMAT", "BEGIN_DATA", "NUMBER_OF_FIELDS", "NUMBER_OF_SETS"})
      if (word == keyword) return true;
  }
  return false;
}

}  // namespace

SpectralFileFormat detect_spectral_file_format(std::string_view path, std::string_view text) {
  const std::string ext = lower_case_extension(path);
  if (ext == ".csv") return SpectralFileFormat::Csv;
  for (const char* cgats : {".sp", ".ti1", ".ti2", ".ti3", ".cgats", ".cgt"})
    if (ext == cgats) return SpectralFileFormat::Cgats;
  if (ext == ".cxf" || has_cxf_root_element(text)) return SpectralFileFormat::Cxf;
  return looks_like_cgats(text) ? SpectralFileFormat::Cgats : SpectralFileFormat::Csv;
}

SpectralTable read_spectral_text(std::string_view text, const std::string& source_name, SpectralCsvLayout csv_layout) {
  switch (detect_spectral_file_format(source_name, text)) {
    case SpectralFileFormat::Cgats: return read_cgats_text(text, source_name);
    case SpectralFileFormat::Cxf: return read_cxf_text(text, source_name);
    case SpectralFileFormat::Csv: break;
  }
  return read_spectral_csv_text(text, source_name, csv_layout);
}

SpectralTable read_spectral_file(const std::string& path, SpectralCsvLayout csv_layout) {
  return read_spectral_text(read_text_file(path), path, csv_layout);
}

}  // namespace specshade
