#pragma once
// A builder for one self-contained HTML5 report file: headings, text, tables, inline SVG
// charts (report/svg_plot.hpp) and PNG images embedded as data: URLs (RFC 2397, base64 of
// RFC 4648). Nothing is fetched from the network: no external style sheet, script, font or
// image, so the file can be archived or mailed and opens the same anywhere.
//
// A small inline script sets, after the load event, body's data-images-ok to "true" when
// every <img> has loaded (complete, naturalWidth > 0) and every top-level <svg> has a
// non-empty bounding box, else "false" (it reads "pending" before), so a headless browser can
// check that the report renders (tests/report_browser_test.sh).

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace specshade {

// An image for HtmlReport::add_side_by_side: PNG bytes with a caption (escaped) and alt text.
struct ReportImage {
  std::vector<std::uint8_t> png;
  std::string caption;
  std::string alt;
  int display_width = 0;  // CSS pixels; 0 = the PNG's own width (shrunk to fit the page)
};

// sRGB-encoded display values in [0, 1] (clamped, NaN -> 0) -> 8-bit PNG bytes with an sRGB
// chunk. The values are NOT linear light: encode linear renders first (srgb_encode).
std::vector<std::uint8_t> display_image_png(const ImageRGB& srgb_display_values_0_1);

// ReportImage of display_image_png(image).
ReportImage report_image(const ImageRGB& srgb_display_values_0_1, std::string caption, int display_width = 0);

class HtmlReport {
 public:
  explicit HtmlReport(std::string title);

  // <h1>..<h6> (level 1..6, else InvalidArgument); the text is escaped. The title is the
  // page's <h1> already.
  void add_heading(std::string text, int level = 2);
  // <p> with escaped text.
  void add_paragraph(std::string text);
  // Raw HTML, inserted as is (the caller keeps it self-contained).
  void add_html(std::string raw);
  // A PNG (signature and IHDR checked, else InvalidArgument) as an <img> with a data: URL.
  // display_width > 0 sets the displayed width in CSS pixels (enlarged pixel-sharp);
  // 0 keeps the PNG's width. Wide images shrink to fit the page.
  void add_image_png(const std::vector<std::uint8_t>& png_bytes, std::string alt, int display_width = 0);
  // add_image_png(display_image_png(image), ...).
  void add_image(const ImageRGB& srgb_display_values_0_1, std::string alt, int display_width = 0);
  // An inline <svg> element (e.g. from svg_plot.hpp); its xmlns attribute, redundant in
  // HTML, is dropped. Throws InvalidArgument unless the text starts with "<svg" and ends
  // with "</svg>" (surrounding whitespace allowed).
  void add_svg(std::string svg);
  // A table with escaped cells; every row must have header.size() cells when the header is
  // not empty (InvalidArgument otherwise).
  void add_table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  // Images in a row with their captions (1..6 images, else InvalidArgument), wrapping on a
  // narrow page.
  void add_side_by_side(const std::vector<ReportImage>& images);

  const std::string& title() const { return title_; }
  // The complete document.
  std::string html() const;
  // Writes html() to path atomically (image/atomic_write.hpp); throws Error naming path.
  void write(const std::string& path) const;

 private:
  std::string title_;
  std::string body_;
};

// Escapes & < > " ' for HTML text and attribute values.
std::string html_escape(const std::string& text);

}  // namespace specshade
