#include "report/html_report.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "image/atomic_write.hpp"
#include "report/base64.hpp"
#include "image/png_io.hpp"
#include "report/svg_plot.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr std::string_view kStyle = R"(body{font-family:sans-serif;max-width:1100px;margin:1.5em auto;padding:0 1em;
color:#222;background:#fff;line-height:1.4}
h1,h2,h3{line-height:1.2}
img{max-width:100%;height:auto}
img.pixelated{image-rendering:pixelated}
svg{max-width:100%;height:auto;display:block;margin:0.5em 0}
table{border-collapse:collapse;margin:0.8em 0;font-variant-numeric:tabular-nums}
th,td{border:1px solid #bbb;padding:0.25em 0.6em;text-align:right}
th{background:#eee}
td:first-child,th:first-child{text-align:left}
.row{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}
figure{margin:0.5em 0}
figcaption{font-size:0.9em;color:#444;max-width:100%}
)";

// Sets body.dataset.imagesOk once the page has loaded (see html_report.hpp).
constexpr std::string_view kScript = R"(window.addEventListener('load', function () {
  var ok = true;
  document.querySelectorAll('img').forEach(function (img) {
    if (!(img.complete && img.naturalWidth > 0)) ok = false;
  });
  document.querySelectorAll('svg').forEach(function (svg) {
    if (svg.parentElement && svg.parentElement.closest('svg')) return;
    var box = svg.getBoundingClientRect();
    if (!(box.width > 0 && box.height > 0)) ok = false;
  });
  document.body.dataset.imagesOk = ok ? 'true' : 'false';
});
)";

struct PngSize {
  std::uint32_t width;
  std::uint32_t height;
};

// Width and height from the IHDR chunk (PNG sec. 11.2.2), which must come first.
PngSize png_size(const std::vector<std::uint8_t>& png) {
  static constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  if (png.size() < 33 || !std::equal(kSignature, kSignature + 8, png.begin()) ||
      std::string_view(reinterpret_cast<const char*>(png.data()) + 12, 4) != "IHDR")
    throw InvalidArgument("HtmlReport: the image is not a PNG (bad signature or no IHDR chunk)");
  const auto be32 = [&](std::size_t at) {
    return (std::uint32_t{png[at]} << 24) | (std::uint32_t{png[at + 1]} << 16) | (std::uint32_t{png[at + 2]} << 8) |
           std::uint32_t{png[at + 3]};
  };
  const PngSize size{be32(16), be32(20)};
  if (size.width == 0 || size.height == 0) throw InvalidArgument("HtmlReport: the PNG has a zero size");
  return size;
}

std::string img_tag(const std::vector<std::uint8_t>& png, const std::string& alt, int display_width) {
  if (display_width < 0) throw InvalidArgument("HtmlReport: the display width must be >= 0");
  const PngSize size = png_size(png);
  std::string attributes;
  if (display_width > 0) {
    const double height = static_cast<double>(size.height) * display_width / static_cast<double>(size.width);
    attributes = " width=\"" + std::to_string(display_width) + "\" height=\"" +
                 std::to_string(std::max(1L, std::lround(height))) + "\"";
    if (static_cast<std::uint32_t>(display_width) > size.width) attributes += " class=\"pixelated\"";
  } else {
    attributes = " width=\"" + std::to_string(size.width) + "\" height=\"" + std::to_string(size.height) + "\"";
  }
  return "<img alt=\"" + html_escape(alt) + "\"" + attributes + " src=\"data:image/png;base64," +
         base64_encode(std::span<const std::uint8_t>(png)) + "\">";
}

}  // namespace

std::string html_escape(const std::string& text) { return xml_escape(text); }

std::vector<std::uint8_t> display_image_png(const ImageRGB& image) {
  PngWriteOptions options;
  options.srgb_chunk = true;
  options.text = {{"Software", "specshade"}};
  return encode_png_rgb8(quantise_8bit(image), options);
}

ReportImage report_image(const ImageRGB& image, std::string caption, int display_width) {
  ReportImage result;
  result.png = display_image_png(image);
  result.alt = caption;
  result.caption = std::move(caption);
  result.display_width = display_width;
  return result;
}

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) {}

void HtmlReport::add_heading(std::string text, int level) {
  if (level < 1 || level > 6) throw InvalidArgument("HtmlReport: heading level must be 1..6");
  const char digit = static_cast<char>('0' + level);
  body_ += std::string("<h") + digit + ">" + html_escape(text) + "</h" + digit + ">\n";
}

void HtmlReport::add_paragraph(std::string text) { body_ += "<p>" + html_escape(text) + "</p>\n"; }

void HtmlReport::add_html(std::string raw) {
  body_ += raw;
  if (raw.empty() || raw.back() != '\n') body_ += '\n';
}

void HtmlReport::add_image_png(const std::vector<std::uint8_t>& png_bytes, std::string alt, int display_width) {
  body_ += "<figure>" + img_tag(png_bytes, alt, display_width) + "</figure>\n";
}

void HtmlReport::add_image(const ImageRGB& image, std::string alt, int display_width) {
  add_image_png(display_image_png(image), std::move(alt), display_width);
}

void HtmlReport::add_svg(std::string svg) {
  const auto first = svg.find_first_not_of(" \t\r\n");
  const auto last = svg.find_last_not_of(" \t\r\n");
  if (first == std::string::npos || svg.compare(first, 4, "<svg") != 0 || last < 5 ||
      svg.compare(last - 5, 6, "</svg>") != 0)
    throw InvalidArgument("HtmlReport: add_svg needs one <svg>...</svg> element");
  svg = svg.substr(first, last + 1 - first);
  const std::string xmlns = " xmlns=\"http://www.w3.org/2000/svg\"";
  const auto tag_end = svg.find('>');
  const auto at = svg.find(xmlns);
  if (at != std::string::npos && at < tag_end) svg.erase(at, xmlns.size());
  body_ += svg + "\n";
}

void HtmlReport::add_table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  std::string out = "<table>\n";
  if (!header.empty()) {
    out += "<thead><tr>";
    for (const auto& cell : header) out += "<th>" + html_escape(cell) + "</th>";
    out += "</tr></thead>\n";
  }
  out += "<tbody>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (!header.empty() && rows[r].size() != header.size())
      throw InvalidArgument("HtmlReport: table row " + std::to_string(r + 1) + " has " +
                            std::to_string(rows[r].size()) + " cells for " + std::to_string(header.size()) +
                            " columns");
    out += "<tr>";
    for (const auto& cell : rows[r]) out += "<td>" + html_escape(cell) + "</td>";
    out += "</tr>\n";
  }
  body_ += out + "</tbody>\n</table>\n";
}

void HtmlReport::add_side_by_side(const std::vector<ReportImage>& images) {
  if (images.empty() || images.size() > 6) throw InvalidArgument("HtmlReport: side by side takes 1..6 images");
  std::string out = "<div class=\"row\">\n";
  for (const ReportImage& image : images) {
    out += "<figure>" + img_tag(image.png, image.alt.empty() ? image.caption : image.alt, image.display_width);
    if (!image.caption.empty()) out += "<figcaption>" + html_escape(image.caption) + "</figcaption>";
    out += "</figure>\n";
  }
  body_ += out + "</div>\n";
}

std::string HtmlReport::html() const {
  std::string out;
  out.reserve(body_.size() + 2048);
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<meta name=\"generator\" content=\"specshade\">\n";
  out += "<title>" + html_escape(title_) + "</title>\n<style>\n";
  out += kStyle;
  out += "</style>\n</head>\n<body data-images-ok=\"pending\">\n";
  out += "<h1>" + html_escape(title_) + "</h1>\n";
  out += body_;
  out += "<script>\n";
  out += kScript;
  out += "</script>\n</body>\n</html>\n";
  return out;
}

void HtmlReport::write(const std::string& path) const { write_file_atomically(path, html()); }

}  // namespace specshade
