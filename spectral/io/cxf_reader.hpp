#pragma once
// Reader of reflectance spectra in CxF3, the XML colour exchange format of X-Rite
// (ISO 17972-1:2015; elements of the CxF3-core schema, namespace
// http://colorexchangeformat.com/CxF3-core), as i1Profiler, ColorPort and PantoneLIVE export
// measurements:
//
//   <cc:CxF xmlns:cc="http://colorexchangeformat.com/CxF3-core">
//     <cc:FileInformation>                       optional: Creator, CreationDate, Description, Comment
//     <cc:Resources>
//       <cc:ObjectCollection>
//         <cc:Object ObjectType="Target" Name="A1" Id="1">
//           <cc:ColorValues>
//             <cc:ReflectanceSpectrum ColorSpecification="CS1" StartWL="380">0.05 0.06 ...</...>
//       <cc:ColorSpecificationCollection>
//         <cc:ColorSpecification Id="CS1">
//           <cc:MeasurementSpec>
//             <cc:WavelengthRange StartWL="380" Increment="10"/>
//
// Elements and attributes are matched by their local name: the prefix ("cc:" above) may be
// any other or absent. The values of a spectrum are whitespace-separated finite numbers
// (text_input.hpp), reflectance factors (1 = the perfect diffuser; the schema bounds them to
// (-0.1, 3)), not rescaled. Their wavelengths are StartWL + i * Increment, each attribute
// taken from the cc:ReflectanceSpectrum itself, else from the cc:WavelengthRange of the
// cc:ColorSpecification it references. The schema has StartWL on both and Increment only on
// cc:WavelengthRange (optional there, with no default); Increment on the spectrum is accepted
// too, and a spectrum whose StartWL or Increment is nowhere is refused rather than guessed.
// EndWL is not in the schema; when either element has it, the number of values must be the
// one it implies.
//
// Each cc:Object with cc:ReflectanceSpectrum elements gives one channel per spectrum,
// labelled by its Name (else Id, else its position "1", "2", ...); an object with several
// spectra (M0, M1, M2 measurement conditions) gives "Name (spec)" for each, spec being the
// ColorSpecification it references (else its position). Objects without a reflectance
// spectrum (only Lab or CMYK values) are skipped with a warning. Every spectrum must be on
// the same wavelengths: spectra of different ranges or steps are refused, naming both, not
// resampled (the file's own data is not altered behind the user's back).
//
// Metadata: "format: cxf", "creator", "created", "description", "comment" (from
// cc:FileInformation, when present), "color_specification" (the ColorSpecification Ids
// referenced, comma-separated), and from the first referenced specification's
// cc:MeasurementSpec "measurement_type", "calibration_standard" and "device" (cc:Device's
// cc:Model). The name is the Description, else the source name.
//
// Input is UTF-8 (with or without a byte order mark). Malformed input throws ParseError with
// the line of the offending element (or value, or of the XML syntax error) and what was
// expected.

#include <string>
#include <string_view>

#include "spectral/spectral_table.hpp"

namespace specshade {

SpectralTable read_cxf_text(std::string_view text, const std::string& source_name);
SpectralTable read_cxf_file(const std::string& path);

// Whether text is XML whose root element's local name is CxF (after an optional byte order
// mark, XML declaration, comments, processing instructions and DOCTYPE). Reads only as far as
// the root element's name; says nothing about the rest being well-formed.
bool has_cxf_root_element(std::string_view text);

}  // namespace specshade
