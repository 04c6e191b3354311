#include "report/heat_map.hpp"

#include "report/nice_numbers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "image/text_renderer.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// 32 entries of matplotlib's 256-entry _viridis_data (lib/matplotlib/_cm_listed.py, CC0 1.0),
// sRGB-encoded: {index in the table, R, G, B} for the indices round(255 k / 31), k = 0..31.
struct ViridisEntry {
  int index;
  double rgb[3];
};
constexpr std::array<ViridisEntry, 32> kViridis = {{
    {0, {0.267004, 0.004874, 0.329415}},
    {8, {0.277018, 0.050344, 0.375715}},
    {16, {0.282327, 0.094955, 0.417331}},
    {25, {0.282623, 0.140926, 0.457517}},
    {33, {0.278012, 0.180367, 0.486697}},
    {41, {0.269308, 0.218818, 0.509577}},
    {49, {0.257322, 0.256130, 0.526563}},
    {58, {0.241237, 0.296485, 0.539709}},
    {66, {0.225863, 0.330805, 0.547314}},
    {74, {0.210503, 0.363727, 0.552206}},
    {82, {0.195860, 0.395433, 0.555276}},
    {90, {0.182256, 0.426184, 0.557120}},
    {99, {0.168126, 0.459988, 0.558082}},
    {107, {0.156270, 0.489624, 0.557936}},
    {115, {0.144759, 0.519093, 0.556572}},
    {123, {0.133743, 0.548535, 0.553541}},
    {132, {0.123463, 0.581687, 0.547445}},
    {140, {0.119423, 0.611141, 0.538982}},
    {148, {0.124780, 0.640461, 0.527068}},
    {156, {0.143303, 0.669459, 0.511215}},
    {165, {0.180653, 0.701402, 0.488189}},
    {173, {0.226397, 0.728888, 0.462789}},
    {181, {0.281477, 0.755203, 0.432552}},
    {189, {0.344074, 0.780029, 0.397381}},
    {197, {0.412913, 0.803041, 0.357269}},
    {206, {0.496615, 0.826376, 0.306377}},
    {214, {0.575563, 0.844566, 0.256415}},
    {222, {0.657642, 0.860219, 0.203082}},
    {230, {0.741388, 0.873449, 0.149561}},
    {239, {0.835270, 0.886029, 0.102646}},
    {247, {0.916242, 0.896091, 0.100717}},
    {255, {0.993248, 0.906157, 0.143936}},
}};

void check_arguments(std::span<const double> values, int width, int height, double max_value) {
  validate_image_size(width, height, "heat map");
  const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (values.size() != expected)
    throw InvalidArgument("heat map: " + std::to_string(values.size()) + " values for a " + std::to_string(width) +
                          " x " + std::to_string(height) + " image");
  if (!(std::isfinite(max_value) && max_value > 0.0))
    throw InvalidArgument("heat map: the maximum value must be finite and > 0");
}

// Up to three significant digits: 0, 0.5, 1.25, 10, 1e+03.
std::string tick_label(double value) {
  return fmt::format("{:.3g}", value);
}

void fill_rect(ImageRGB& image, int x0, int y0, int x1, int y1, const Eigen::Array3f& colour) {
  for (int y = std::max(y0, 0); y < std::min(y1, image.height()); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, image.width()); ++x) image.at(x, y) = colour;
}

}  // namespace

Eigen::Array3f viridis(double t) {
  if (std::isnan(t)) t = 0.0;
  const double position = 255.0 * std::clamp(t, 0.0, 1.0);  // in table entries
  std::size_t i = 0;
  while (i + 2 < kViridis.size() && position >= kViridis[i + 1].index) ++i;
  const ViridisEntry& a = kViridis[i];
  const ViridisEntry& b = kViridis[i + 1];
  const double f = std::clamp((position - a.index) / (b.index - a.index), 0.0, 1.0);
  Eigen::Array3f colour;
  for (int c = 0; c < 3; ++c) colour[c] = static_cast<float>(a.rgb[c] + f * (b.rgb[c] - a.rgb[c]));
  return colour;
}

ImageRGB heat_map(std::span<const double> values, int width, int height, double max_value) {
  check_arguments(values, width, height, max_value);
  ImageRGB image(width, height);
  float* out = image.data();
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    const Eigen::Array3f colour = std::isnan(v) ? heat_map_no_data_colour() : viridis(v / max_value);
    out[3 * i] = colour[0];
    out[3 * i + 1] = colour[1];
    out[3 * i + 2] = colour[2];
  }
  return image;
}

ImageRGB heat_map_with_colour_bar(std::span<const double> values, int width, int height, double max_value,
                                  const std::string& label) {
  const ImageRGB map = heat_map(values, width, height, max_value);
  const int s = height >= 360 ? 2 : 1;  // scale of the bar and its spacing
  const int text_px = 11 * s;            // em size of the labels
  const TextRenderer& text = label_text();
  const int margin = 6 * s;
  const int gap = 10 * s;
  const int bar_width = 14 * s;
  const int tick_length = 3 * s;
  const int label_height = text.line_height(text_px);
  const int bar_top = margin + label_height + 6 * s;
  const std::vector<double> ticks = nice_ticks_from_zero(max_value);
  std::vector<std::string> tick_text;
  int widest_tick = 0;
  for (const double tick : ticks) {
    tick_text.push_back(tick_label(tick));
    widest_tick = std::max(widest_tick, text.measure(tick_text.back(), text_px).width);
  }
  const int total_height = std::max(height, bar_top + 80 * s + label_height / 2 + margin);
  const int bar_bottom = total_height - 1 - margin - label_height / 2;  // last row of the bar
  const int area_x = width + gap;
  const int area_width =
      std::max(bar_width + tick_length + 2 * s + widest_tick, text.measure(label, text_px).width) + margin;
  ImageRGB image(area_x + area_width, total_height, Eigen::Array3f::Ones());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.at(x, y) = map.at(x, y);

  const Eigen::Array3f ink = Eigen::Array3f::Constant(0.1f);
  const Eigen::Array3f frame = Eigen::Array3f::Constant(0.35f);
  text.draw(image, area_x, margin, label, text_px, ink);
  fill_rect(image, area_x - 1, bar_top - 1, area_x + bar_width + 1, bar_bottom + 2, frame);
  for (int y = bar_top; y <= bar_bottom; ++y) {
    const double t = static_cast<double>(bar_bottom - y) / static_cast<double>(bar_bottom - bar_top);
    fill_rect(image, area_x, y, area_x + bar_width, y + 1, viridis(t));
  }
  const int bar_right = area_x + bar_width;
  for (std::size_t k = 0; k < ticks.size(); ++k) {
    const double t = ticks[k] / max_value;
    const int y = static_cast<int>(std::lround(bar_bottom - t * (bar_bottom - bar_top)));
    fill_rect(image, bar_right, y - s / 2, bar_right + tick_length, y - s / 2 + s, ink);
    text.draw(image, bar_right + tick_length + 2 * s, y - label_height / 2, tick_text[k], text_px, ink);
  }
  return image;
}

}  // namespace specshade
