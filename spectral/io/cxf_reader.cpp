#include "spectral/io/cxf_reader.hpp"

#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <initializer_list>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "spectral/errors.hpp"
#include "spectral/io/text_input.hpp"

namespace specshade {

namespace {

std::string_view local_name(std::string_view qualified) {
  const std::size_t colon = qualified.rfind(':');
  return colon == std::string_view::npos ? qualified : qualified.substr(colon + 1);
}

bool is_element(const pugi::xml_node& node, std::string_view name) {
  return node.type() == pugi::node_element && local_name(node.name()) == name;
}

std::vector<pugi::xml_node> child_elements(const pugi::xml_node& parent, std::string_view name) {
  std::vector<pugi::xml_node> found;
  for (const pugi::xml_node& child : parent.children())
    if (is_element(child, name)) found.push_back(child);
  return found;
}

pugi::xml_node first_child_element(const pugi::xml_node& parent, std::string_view name) {
  for (const pugi::xml_node& child : parent.children())
    if (is_element(child, name)) return child;
  return {};
}

pugi::xml_attribute attribute(const pugi::xml_node& node, std::string_view name) {
  for (const pugi::xml_attribute& a : node.attributes())
    if (local_name(a.name()) == name) return a;
  return {};
}

bool is_xml_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim_xml_space(std::string_view s) {
  while (!s.empty() && is_xml_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_xml_space(s.back())) s.remove_suffix(1);
  return s;
}

// The text content of an element (its character data and CDATA children), trimmed.
std::string element_text(const pugi::xml_node& node) {
  std::string text;
  for (const pugi::xml_node& child : node.children())
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) text += child.value();
  return std::string(trim_xml_space(text));
}

// The shortest text that reads back as the same double.
std::string format_nm_exactly(double wavelength_nm) { return fmt::format("{}", wavelength_nm); }

// The wavelengths of one spectrum, and the elements they were read from (for messages).
struct Grid {
  double start_nm = 0;
  double increment_nm = 0;
  std::vector<double> wavelengths_nm;

  std::string describe() const {
    return format_nm_exactly(wavelengths_nm.front()) + "-" + format_nm_exactly(wavelengths_nm.back()) + " nm in " +
           format_nm_exactly(increment_nm) + " nm steps (" + std::to_string(wavelengths_nm.size()) + " values)";
  }
};

// One cc:ReflectanceSpectrum as read, with where it came from (for messages).
struct CxfSpectrum {
  std::string object_name;
  std::string specification_id;
  std::size_t index_in_object = 0;  // 1-based
  std::size_t spectra_in_object = 0;
  std::size_t line = 0;
  Grid grid;
  std::vector<double> values;
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  SpectralTable read() {
    pugi::xml_document document;
    const pugi::xml_parse_result parsed =
        document.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!parsed)
      throw ParseError(source_, line_at(parsed.offset),
                       std::string("malformed XML: ") + parsed.description() + "; expected a CxF3 document");
    const pugi::xml_node root = document.document_element();
    if (!is_element(root, "CxF"))
      throw ParseError(source_, line_of(root),
                       std::string("root element is <") + root.name() + ">; expected cc:CxF (a CxF3 document)");

    SpectralTable result;
    result.source = source_;
    result.metadata["format"] = "cxf";
    if (const pugi::xml_node info = first_child_element(root, "FileInformation")) {
      for (const auto& [element, key] : {std::pair{"Creator", "creator"}, std::pair{"CreationDate", "created"},
                                         std::pair{"Description", "description"}, std::pair{"Comment", "comment"}})
        if (const pugi::xml_node child = first_child_element(info, element)) {
          const std::string value = element_text(child);
          if (!value.empty()) result.metadata[key] = value;
        }
    }

    const std::vector<pugi::xml_node> resources = child_elements(root, "Resources");
    for (const pugi::xml_node& r : resources)
      for (const pugi::xml_node& collection : child_elements(r, "ColorSpecificationCollection"))
        for (const pugi::xml_node& specification : child_elements(collection, "ColorSpecification"))
          add_specification(specification);

    // Where a file without spectra says it has none: its first object collection, else its
    // resources, else its root.
    pugi::xml_node where_objects_belong = resources.empty() ? root : resources.front();
    bool seen_collection = false;
    std::vector<CxfSpectrum> spectra;
    std::size_t object_index = 0;
    for (const pugi::xml_node& r : resources)
      for (const pugi::xml_node& collection : child_elements(r, "ObjectCollection")) {
        if (!seen_collection) where_objects_belong = collection;
        seen_collection = true;
        for (const pugi::xml_node& object : child_elements(collection, "Object"))
          read_object(object, ++object_index, spectra, result.warnings);
      }
    if (spectra.empty())
      throw ParseError(source_, line_of(where_objects_belong),
                       object_index == 0 ? "no cc:Object in a cc:Resources/cc:ObjectCollection; expected CxF3 "
                                           "reflectance data"
                                         : "no cc:Object with a cc:ReflectanceSpectrum (" +
                                               std::to_string(object_index) +
                                               " objects without one); expected CxF3 reflectance data");

    const CxfSpectrum& first = spectra.front();
    for (const CxfSpectrum& s : spectra)
      if (s.grid.wavelengths_nm != first.grid.wavelengths_nm)
        throw ParseError(source_, s.line,
                         "cc:ReflectanceSpectrum of object '" + s.object_name + "' covers " + s.grid.describe() +
                             ", but that of object '" + first.object_name + "' (line " + std::to_string(first.line) +
                             ") covers " + first.grid.describe() +
                             "; expected every spectrum on the same wavelengths (resample them to one range "
                             "before exporting)");

    const auto rows = static_cast<Eigen::Index>(first.grid.wavelengths_nm.size());
    const auto cols = static_cast<Eigen::Index>(spectra.size());
    Eigen::MatrixXd values(rows, cols);
    std::vector<std::string> labels;
    std::vector<std::string> specification_ids;
    for (Eigen::Index c = 0; c < cols; ++c) {
      const CxfSpectrum& s = spectra[static_cast<std::size_t>(c)];
      for (Eigen::Index r = 0; r < rows; ++r) values(r, c) = s.values[static_cast<std::size_t>(r)];
      std::string label = s.object_name;
      if (s.spectra_in_object > 1)
        label += " (" + (s.specification_id.empty() ? std::to_string(s.index_in_object) : s.specification_id) + ")";
      labels.push_back(std::move(label));
      if (!s.specification_id.empty() &&
          std::find(specification_ids.begin(), specification_ids.end(), s.specification_id) == specification_ids.end())
        specification_ids.push_back(s.specification_id);
    }
    if (!specification_ids.empty()) {
      std::string joined;
      for (const std::string& id : specification_ids) joined += (joined.empty() ? "" : ", ") + id;
      result.metadata["color_specification"] = joined;
      add_measurement_metadata(specifications_.at(specification_ids.front()).node, result.metadata);
    }

    std::string name = result.metadata_value("description").value_or(source_);
    try {
      result.distributions =
          MultiSpectralDistributions(first.grid.wavelengths_nm, std::move(values), std::move(labels), std::move(name));
    } catch (const InvalidArgument& e) {  // not expected: values and wavelengths are checked above
      throw ParseError(source_, first.line, e.what());
    }
    return result;
  }

 private:
  struct Specification {
    pugi::xml_node node;
    pugi::xml_node wavelength_range;  // may be empty
  };

  // The line of a byte offset: 1 + the newlines before it (found once, then searched).
  std::size_t line_at(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    if (!newlines_indexed_) {
      for (std::size_t i = text_.find('\n'); i != std::string_view::npos; i = text_.find('\n', i + 1))
        newline_offsets_.push_back(i);
      newlines_indexed_ = true;
    }
    const auto before = std::lower_bound(newline_offsets_.begin(), newline_offsets_.end(), static_cast<std::size_t>(offset));
    return 1 + static_cast<std::size_t>(before - newline_offsets_.begin());
  }
  std::size_t line_of(const pugi::xml_node& node) const { return node ? line_at(node.offset_debug()) : 0; }

  void add_specification(const pugi::xml_node& specification) {
    const pugi::xml_attribute id = attribute(specification, "Id");
    if (!id) return;  // nothing can reference it
    Specification s{specification, {}};
    if (const pugi::xml_node measurement = first_child_element(specification, "MeasurementSpec"))
      s.wavelength_range = first_child_element(measurement, "WavelengthRange");
    const auto [it, inserted] = specifications_.emplace(id.value(), s);
    if (!inserted)
      throw ParseError(source_, line_of(specification),
                       std::string("cc:ColorSpecification Id='") + id.value() + "' is defined twice (first at line " +
                           std::to_string(line_of(it->second.node)) + "); expected unique Ids");
  }

  static void add_measurement_metadata(const pugi::xml_node& specification,
                                       std::map<std::string, std::string>& metadata) {
    const pugi::xml_node measurement = first_child_element(specification, "MeasurementSpec");
    if (!measurement) return;
    const auto put = [&](const char* key, const pugi::xml_node& node) {
      if (!node) return;
      const std::string value = element_text(node);
      if (!value.empty()) metadata[key] = value;
    };
    put("measurement_type", first_child_element(measurement, "MeasurementType"));
    put("calibration_standard", first_child_element(measurement, "CalibrationStandard"));
    if (const pugi::xml_node device = first_child_element(measurement, "Device"))
      put("device", first_child_element(device, "Model"));
  }

  // A wavelength attribute (StartWL, Increment, EndWL) of the spectrum, else of its
  // specification's cc:WavelengthRange, as a finite number; nullopt when neither has it.
  std::optional<double> wavelength_attribute(const pugi::xml_node& spectrum, const Specification* specification,
                                             const char* name, const std::string& object_name) const {
    pugi::xml_node holder = spectrum;
    pugi::xml_attribute a = attribute(spectrum, name);
    if (!a && specification && specification->wavelength_range) {
      holder = specification->wavelength_range;
      a = attribute(holder, name);
    }
    if (!a) return std::nullopt;
    const std::string_view text = trim_xml_space(a.value());
    const ParsedNumber parsed = parse_finite_number(text);
    if (!parsed.ok())
      throw ParseError(source_, line_of(holder),
                       "<" + std::string(holder.name()) + "> of object '" + object_name + "', attribute " + name +
                           ": " + number_problem_message(text, parsed.problem));
    return parsed.value;
  }

  void read_object(const pugi::xml_node& object, std::size_t object_index, std::vector<CxfSpectrum>& spectra,
                   std::vector<std::string>& warnings) const {
    std::string name = attribute(object, "Name").value();
    if (name.empty()) name = attribute(object, "Id").value();
    if (name.empty()) name = std::to_string(object_index);

    std::vector<pugi::xml_node> elements;
    for (const pugi::xml_node& values : child_elements(object, "ColorValues"))
      for (const pugi::xml_node& spectrum : child_elements(values, "ReflectanceSpectrum")) elements.push_back(spectrum);
    if (elements.empty()) {
      warnings.push_back(source_ + ":" + std::to_string(line_of(object)) + ": cc:Object '" + name +
                         "' has no cc:ReflectanceSpectrum; skipped");
      return;
    }
    for (std::size_t k = 0; k < elements.size(); ++k)
      spectra.push_back(read_spectrum(elements[k], name, k + 1, elements.size()));
  }

  CxfSpectrum read_spectrum(const pugi::xml_node& element, const std::string& object_name, std::size_t index,
                         std::size_t count) const {
    CxfSpectrum s;
    s.object_name = object_name;
    s.index_in_object = index;
    s.spectra_in_object = count;
    s.line = line_of(element);
    const std::string where = "cc:ReflectanceSpectrum of object '" + object_name + "'";

    const Specification* specification = nullptr;
    if (const pugi::xml_attribute reference = attribute(element, "ColorSpecification")) {
      s.specification_id = reference.value();
      const auto it = specifications_.find(s.specification_id);
      if (it == specifications_.end())
        throw ParseError(source_, s.line,
                         "cc:ReflectanceSpectrum references ColorSpecification '" + s.specification_id +
                             "' which is not defined; expected a cc:ColorSpecification with Id='" +
                             s.specification_id + "' in cc:ColorSpecificationCollection");
      specification = &it->second;
    }

    const auto start = wavelength_attribute(element, specification, "StartWL", object_name);
    const auto increment = wavelength_attribute(element, specification, "Increment", object_name);
    const auto end = wavelength_attribute(element, specification, "EndWL", object_name);
    if (!start || !increment) {
      const std::string missing = !start && !increment ? "StartWL and Increment" : !start ? "StartWL" : "Increment";
      const std::string origin = specification ? "its cc:ColorSpecification '" + s.specification_id + "'"
                                               : std::string("no ColorSpecification attribute");
      throw ParseError(source_, s.line,
                       where + " has no " + missing + " (" + origin +
                           "); expected them on the spectrum or on the cc:WavelengthRange of the "
                           "cc:ColorSpecification it references");
    }
    if (!(*increment > 0))
      throw ParseError(source_, s.line,
                       where + ": Increment is " + format_nm_exactly(*increment) + "; expected a positive step in nm");

    // Values, each with the line it is on.
    for (const pugi::xml_node& child : element.children()) {
      if (child.type() != pugi::node_pcdata && child.type() != pugi::node_cdata) continue;
      const std::string_view value = child.value();
      std::size_t line = line_of(child);
      std::size_t i = 0;
      while (i < value.size()) {
        if (is_xml_space(value[i])) {
          if (value[i] == '\n') ++line;
          ++i;
          continue;
        }
        const std::size_t begin = i;
        while (i < value.size() && !is_xml_space(value[i])) ++i;
        const std::string_view token = value.substr(begin, i - begin);
        const ParsedNumber parsed = parse_finite_number(token);
        if (!parsed.ok())
          throw ParseError(source_, line,
                           where + ", value " + std::to_string(s.values.size() + 1) + ": " +
                               number_problem_message(token, parsed.problem));
        s.values.push_back(parsed.value);
      }
    }
    if (s.values.empty())
      throw ParseError(source_, s.line, where + " holds no values; expected whitespace-separated reflectance factors");

    if (end) {
      const double steps = (*end - *start) / *increment;
      const double expected = std::round(steps) + 1;
      if (!(std::abs(steps - std::round(steps)) <= 1e-6 * std::max(1.0, std::abs(steps))) || expected < 1)
        throw ParseError(source_, s.line,
                         where + ": StartWL " + format_nm_exactly(*start) + ", EndWL " + format_nm_exactly(*end) + " and Increment " +
                             format_nm_exactly(*increment) + " do not make a whole number of steps; expected EndWL = StartWL "
                                                     "+ n * Increment");
      if (expected != static_cast<double>(s.values.size()))
        throw ParseError(source_, s.line,
                         where + " has " + std::to_string(s.values.size()) + " values; expected " +
                             fmt::format("{}", expected) + " for " + format_nm_exactly(*start) + "-" + format_nm_exactly(*end) +
                             " nm in " + format_nm_exactly(*increment) + " nm steps");
    }

    s.grid.start_nm = *start;
    s.grid.increment_nm = *increment;
    s.grid.wavelengths_nm.reserve(s.values.size());
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      const double w = *start + static_cast<double>(i) * *increment;
      if (!std::isfinite(w) || (i > 0 && !(w > s.grid.wavelengths_nm.back())))
        throw ParseError(source_, s.line,
                         where + ": StartWL " + format_nm_exactly(*start) + " + " + std::to_string(i) + " x Increment " +
                             format_nm_exactly(*increment) + " is not a finite wavelength above the previous one; expected "
                                                     "wavelengths in nm");
      s.grid.wavelengths_nm.push_back(w);
    }
    return s;
  }

  std::string_view text_;
  const std::string& source_;
  std::map<std::string, Specification> specifications_;
  mutable std::vector<std::size_t> newline_offsets_;
  mutable bool newlines_indexed_ = false;
};

// text without leading XML whitespace.
std::string_view skip_space(std::string_view text) {
  while (!text.empty() && is_xml_space(text.front())) text.remove_prefix(1);
  return text;
}

}  // namespace

SpectralTable read_cxf_text(std::string_view text, const std::string& source_name) {
  return Reader(without_utf8_bom(text), source_name).read();
}

SpectralTable read_cxf_file(const std::string& path) { return read_cxf_text(read_text_file(path), path); }

bool has_cxf_root_element(std::string_view text) {
  text = skip_space(without_utf8_bom(text));
  while (!text.empty() && text.front() == '<') {
    std::string_view terminator;
    if (text.starts_with("<?")) terminator = "?>";
    else if (text.starts_with("<!--")) terminator = "-->";
    else if (text.starts_with("<!")) {
      // DOCTYPE, possibly with an internal subset in brackets.
      const std::size_t bracket = text.find('[');
      const std::size_t close = text.find('>');
      terminator = bracket != std::string_view::npos && bracket < close ? "]>" : ">";
    } else {
      std::size_t end = 1;
      while (end < text.size() && !is_xml_space(text[end]) && text[end] != '>' && text[end] != '/') ++end;
      return local_name(text.substr(1, end - 1)) == "CxF";
    }
    const std::size_t close = text.find(terminator);
    if (close == std::string_view::npos) return false;
    text = skip_space(text.substr(close + terminator.size()));
  }
  return false;
}

}  // namespace specshade
