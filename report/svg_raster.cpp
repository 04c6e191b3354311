#include "report/svg_raster.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "image/text_renderer.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  bool closing = false;       // </name>
  bool self_closing = false;  // <name .../>
  std::string text;           // character data after the tag, up to the next tag
};

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t end = s.find(';', i);
    if (end == std::string::npos) throw InvalidArgument("SVG raster: unterminated entity");
    const std::string entity = s.substr(i + 1, end - i - 1);
    if (entity == "amp") out += '&';
    else if (entity == "lt") out += '<';
    else if (entity == "gt") out += '>';
    else if (entity == "quot") out += '"';
    else if (entity == "#39" || entity == "apos") out += '\'';
    else throw InvalidArgument("SVG raster: unknown entity &" + entity + ";");
    i = end;
  }
  return out;
}

// The tags of the document in order (declarations and comments skipped).
std::vector<Element> tokenise(const std::string& svg) {
  std::vector<Element> elements;
  std::size_t i = svg.find('<');
  while (i != std::string::npos) {
    if (svg.compare(i, 2, "<?") == 0 || svg.compare(i, 4, "<!--") == 0) {
      const std::size_t end = svg.find(svg.compare(i, 2, "<?") == 0 ? "?>" : "-->", i);
      if (end == std::string::npos) throw InvalidArgument("SVG raster: unterminated declaration");
      i = svg.find('<', end);
      continue;
    }
    const std::size_t end = svg.find('>', i);
    if (end == std::string::npos) throw InvalidArgument("SVG raster: unterminated tag");
    Element e;
    std::string tag = svg.substr(i + 1, end - i - 1);
    if (!tag.empty() && tag.front() == '/') {
      e.closing = true;
      tag.erase(0, 1);
    }
    if (!tag.empty() && tag.back() == '/') {
      e.self_closing = true;
      tag.pop_back();
    }
    std::size_t p = 0;
    while (p < tag.size() && !std::isspace(static_cast<unsigned char>(tag[p]))) ++p;
    e.name = tag.substr(0, p);
    while (p < tag.size()) {
      while (p < tag.size() && std::isspace(static_cast<unsigned char>(tag[p]))) ++p;
      if (p >= tag.size()) break;
      const std::size_t eq = tag.find('=', p);
      if (eq == std::string::npos || eq + 1 >= tag.size() || (tag[eq + 1] != '"' && tag[eq + 1] != '\''))
        throw InvalidArgument("SVG raster: malformed attribute in <" + e.name + ">");
      const std::size_t close = tag.find(tag[eq + 1], eq + 2);
      if (close == std::string::npos) throw InvalidArgument("SVG raster: unterminated attribute in <" + e.name + ">");
      e.attributes[tag.substr(p, eq - p)] = unescape(tag.substr(eq + 2, close - eq - 2));
      p = close + 1;
    }
    i = svg.find('<', end);
    e.text = unescape(svg.substr(end + 1, (i == std::string::npos ? svg.size() : i) - end - 1));
    elements.push_back(std::move(e));
  }
  return elements;
}

std::optional<Eigen::Array3f> parse_colour(const std::string& c) {
  if (c == "none" || c.empty()) return std::nullopt;
  if (c == "white") return Eigen::Array3f(1, 1, 1);
  if (c == "black") return Eigen::Array3f(0, 0, 0);
  const auto hex = [&](std::size_t at, std::size_t n) {
    const int v = std::stoi(c.substr(at, n), nullptr, 16);
    return static_cast<float>(n == 1 ? v * 17 : v) / 255.0f;
  };
  const bool ok = c[0] == '#' && (c.size() == 7 || c.size() == 4) &&
                  std::all_of(c.begin() + 1, c.end(), [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)); });
  if (!ok) throw InvalidArgument("SVG raster: unsupported colour '" + c + "' (expected #rrggbb, white, black or none)");
  if (c.size() == 4) return Eigen::Array3f(hex(1, 1), hex(2, 1), hex(3, 1));
  return Eigen::Array3f(hex(1, 2), hex(3, 2), hex(5, 2));
}

std::vector<double> numbers(const std::string& text) {
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  std::vector<double> out;
  double v;
  while (in >> v) out.push_back(v);
  return out;
}

struct Style {
  std::string fill = "#000000";
  std::string stroke = "none";
  double stroke_width = 1.0;
  std::string dash;
  double font_size = 16.0;
  std::string anchor = "start";
  bool bold = false;
  double dx = 0.0, dy = 0.0;                                 // user units to the parent image's (scaled below)
  double clip_x0 = -1e9, clip_y0 = -1e9, clip_x1 = 1e9, clip_y1 = 1e9;  // in image pixels
};

class Canvas {
 public:
  Canvas(int width, int height, double scale) : image_(width, height, Eigen::Array3f(1, 1, 1)), scale_(scale) {}
  ImageRGB& image() { return image_; }
  double scale() const { return scale_; }

  // Coverage in [0, 1] per pixel of the box [x0, x1) x [y0, y1) (clipped), composited with colour.
  template <typename CoverageFn>
  void paint(double x0, double y0, double x1, double y1, const Style& s, const Eigen::Array3f& colour, CoverageFn cover) {
    const int ix0 = std::max({0, static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(s.clip_x0))});
    const int iy0 = std::max({0, static_cast<int>(std::floor(y0)), static_cast<int>(std::floor(s.clip_y0))});
    const int ix1 = std::min({image_.width(), static_cast<int>(std::ceil(x1)), static_cast<int>(std::ceil(s.clip_x1))});
    const int iy1 = std::min({image_.height(), static_cast<int>(std::ceil(y1)), static_cast<int>(std::ceil(s.clip_y1))});
    for (int y = iy0; y < iy1; ++y)
      for (int x = ix0; x < ix1; ++x) {
        const double a = std::clamp(cover(x + 0.5, y + 0.5), 0.0, 1.0);
        if (a > 0.0) image_.at(x, y) += static_cast<float>(a) * (colour - image_.at(x, y));
      }
  }

  // A stroked path (pixel coordinates), dashed by s.dash, as the union of its segments.
  void stroke(const std::vector<std::pair<double, double>>& path, const Style& s) {
    const auto colour = parse_colour(s.stroke);
    if (!colour || path.size() < 2) return;
    const double half = 0.5 * s.stroke_width * scale_;
    std::vector<std::array<double, 4>> segments;
    std::vector<double> dashes = numbers(s.dash);
    for (double& d : dashes) d *= scale_;
    double total = 0;
    for (double d : dashes) total += d;
    std::size_t dash_index = 0;
    double dash_left = dashes.empty() ? 0.0 : dashes[0];
    bool on = true;
    for (std::size_t i = 1; i < path.size(); ++i) {
      auto [x0, y0] = path[i - 1];
      const auto [x1, y1] = path[i];
      double length = std::hypot(x1 - x0, y1 - y0);
      if (dashes.empty() || total <= 0.0) {
        segments.push_back({x0, y0, x1, y1});
        continue;
      }
      while (length > 0.0) {
        const double step = std::min(length, dash_left);
        const double t = step / length;
        const double xe = x0 + t * (x1 - x0), ye = y0 + t * (y1 - y0);
        if (on) segments.push_back({x0, y0, xe, ye});
        x0 = xe, y0 = ye;
        length -= step;
        dash_left -= step;
        if (dash_left <= 1e-9) {
          dash_index = (dash_index + 1) % dashes.size();
          dash_left = dashes[dash_index];
          on = !on;
        }
      }
    }
    if (segments.empty()) return;
    double bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;
    for (const auto& g : segments) {
      bx0 = std::min({bx0, g[0], g[2]}), bx1 = std::max({bx1, g[0], g[2]});
      by0 = std::min({by0, g[1], g[3]}), by1 = std::max({by1, g[1], g[3]});
    }
    // A pixel's coverage: of its nearest segment (no double compositing at joints).
    // Segments are bucketed by rows of 16 px so that long paths stay fast.
    const double pad = half + 1.0;
    const int row0 = static_cast<int>(std::floor((by0 - pad) / 16.0));
    const int rows = static_cast<int>(std::floor((by1 + pad) / 16.0)) - row0 + 1;
    std::vector<std::vector<std::size_t>> bucket(static_cast<std::size_t>(std::max(rows, 1)));
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const auto& g = segments[k];
      const int r0 = static_cast<int>(std::floor((std::min(g[1], g[3]) - pad) / 16.0)) - row0;
      const int r1 = static_cast<int>(std::floor((std::max(g[1], g[3]) + pad) / 16.0)) - row0;
      for (int r = std::max(r0, 0); r <= std::min(r1, rows - 1); ++r) bucket[static_cast<std::size_t>(r)].push_back(k);
    }
    paint(bx0 - pad, by0 - pad, bx1 + pad, by1 + pad, s, *colour, [&](double px, double py) {
      double best = 1e300;
      const int r = static_cast<int>(std::floor(py / 16.0)) - row0;
      if (r < 0 || r >= rows) return 0.0;
      for (std::size_t k : bucket[static_cast<std::size_t>(r)]) {
        const auto& g = segments[k];
        const double vx = g[2] - g[0], vy = g[3] - g[1];
        const double len2 = vx * vx + vy * vy;
        const double t = len2 > 0 ? std::clamp(((px - g[0]) * vx + (py - g[1]) * vy) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(px - g[0] - t * vx, py - g[1] - t * vy));
      }
      // A line thinner than a pixel is drawn a pixel wide at proportionally lower coverage.
      const double w = std::max(half, 0.5);
      return std::clamp(w + 0.5 - best, 0.0, 1.0) * std::min(1.0, half / 0.5);
    });
  }

  // Even-odd fill of a closed polygon (pixel coordinates): 4 sub-rows per row, exact spans along x.
  void fill(const std::vector<std::pair<double, double>>& polygon, const Style& s) {
    const auto colour = parse_colour(s.fill);
    if (!colour || polygon.size() < 3) return;
    double by0 = 1e300, by1 = -1e300, bx0 = 1e300, bx1 = -1e300;
    for (const auto& [x, y] : polygon)
      bx0 = std::min(bx0, x), bx1 = std::max(bx1, x), by0 = std::min(by0, y), by1 = std::max(by1, y);
    const int x_start = std::max(0, static_cast<int>(std::floor(bx0)));
    const int width = std::max(0, std::min(image_.width(), static_cast<int>(std::ceil(bx1)) + 1) - x_start);
    const int y_start = std::max(0, static_cast<int>(std::floor(by0)));
    const int y_end = std::min(image_.height(), static_cast<int>(std::ceil(by1)) + 1);
    std::vector<double> coverage(static_cast<std::size_t>(width));
    for (int y = y_start; y < y_end; ++y) {
      std::fill(coverage.begin(), coverage.end(), 0.0);
      for (int sub = 0; sub < 4; ++sub) {
        const double sy = y + (sub + 0.5) / 4.0;
        std::vector<double> xs;
        for (std::size_t i = 0; i < polygon.size(); ++i) {
          const auto [xa, ya] = polygon[i];
          const auto [xb, yb] = polygon[(i + 1) % polygon.size()];
          if ((ya <= sy) != (yb <= sy)) xs.push_back(xa + (sy - ya) / (yb - ya) * (xb - xa));
        }
        std::sort(xs.begin(), xs.end());
        for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
          const double a = std::max(xs[k], static_cast<double>(x_start)), b = std::min(xs[k + 1], double(x_start + width));
          for (int x = static_cast<int>(std::floor(a)); x < b; ++x) {
            const double lo = std::max(a, static_cast<double>(x)), hi = std::min(b, x + 1.0);
            if (hi > lo) coverage[static_cast<std::size_t>(x - x_start)] += 0.25 * (hi - lo);
          }
        }
      }
      paint(x_start, y, x_start + width, y + 1, s, *colour,
            [&](double px, double) { return coverage[static_cast<std::size_t>(static_cast<int>(px) - x_start)]; });
    }
  }

  void circle(double cx, double cy, double r, const Style& s) {
    if (const auto f = parse_colour(s.fill))
      paint(cx - r - 1, cy - r - 1, cx + r + 1, cy + r + 1, s, *f,
            [&](double px, double py) { return r + 0.5 - std::hypot(px - cx, py - cy); });
    if (const auto c = parse_colour(s.stroke)) {
      const double half = 0.5 * s.stroke_width * scale_;
      paint(cx - r - half - 1, cy - r - half - 1, cx + r + half + 1, cy + r + half + 1, s, *c, [&](double px, double py) {
        return std::clamp(std::max(half, 0.5) + 0.5 - std::abs(std::hypot(px - cx, py - cy) - r), 0.0, 1.0) *
               std::min(1.0, half / 0.5);
      });
    }
  }

  // Text with its baseline at y; rotated -90° about (x, y) when `vertical`.
  void text(double x, double y, const std::string& utf8, const Style& s, bool vertical) {
    const auto colour = parse_colour(s.fill);
    if (!colour || utf8.empty()) return;
    const TextRenderer& font = label_text();
    const int size = std::clamp(static_cast<int>(std::lround(s.font_size * scale_)), 4, 256);
    const TextBox box = font.measure(utf8, size);
    const int ascent = static_cast<int>(std::lround(0.8 * font.line_height(size)));  // DejaVu: ascender / line ~ 0.8
    ImageRGB ink(box.width + 2, box.height, Eigen::Array3f::Zero());
    font.draw(ink, 0, 0, utf8, size, Eigen::Array3f(1, 1, 1));
    if (s.bold) font.draw(ink, 1, 0, utf8, size, Eigen::Array3f(1, 1, 1));
    const double shift = s.anchor == "middle" ? box.width / 2.0 : s.anchor == "end" ? box.width : 0.0;
    for (int j = 0; j < ink.height(); ++j)
      for (int i = 0; i < ink.width(); ++i) {
        const float a = ink.at(i, j).maxCoeff();
        if (a <= 0.0f) continue;
        // Along the text: i - shift; across: j - ascent (baseline at 0).
        const double u = i - shift, v = j - ascent;
        const int px = static_cast<int>(std::lround(vertical ? x + v : x + u));
        const int py = static_cast<int>(std::lround(vertical ? y - u : y + v));
        if (px < 0 || py < 0 || px >= image_.width() || py >= image_.height() || px < s.clip_x0 || px >= s.clip_x1 ||
            py < s.clip_y0 || py >= s.clip_y1)
          continue;
        image_.at(px, py) += a * (*colour - image_.at(px, py));
      }
  }

 private:
  ImageRGB image_;
  double scale_;
};

double attribute(const Element& e, const std::string& name, double fallback = 0.0) {
  const auto it = e.attributes.find(name);
  return it == e.attributes.end() ? fallback : std::stod(it->second);
}

}  // namespace

ImageRGB rasterise_svg_plot(const std::string& svg, int scale) {
  if (scale < 1 || scale > 4) throw InvalidArgument("SVG raster: scale must be 1..4");
  const std::vector<Element> elements = tokenise(svg);
  if (elements.empty() || elements.front().name != "svg") throw InvalidArgument("SVG raster: not an <svg> document");
  const int width = static_cast<int>(attribute(elements.front(), "width"));
  const int height = static_cast<int>(attribute(elements.front(), "height"));
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw InvalidArgument("SVG raster: the root <svg> needs width and height in 1..16384");
  Canvas canvas(width * scale, height * scale, scale);
  const double k = scale;
  std::vector<Style> stack{Style{}};
  for (const Element& e : elements) {
    if (e.closing) {
      if (stack.size() <= 1) throw InvalidArgument("SVG raster: unbalanced </" + e.name + ">");
      stack.pop_back();
      continue;
    }
    Style s = stack.back();
    const auto set = [&](const char* name, std::string& field) {
      if (const auto it = e.attributes.find(name); it != e.attributes.end()) field = it->second;
    };
    set("fill", s.fill);
    set("stroke", s.stroke);
    set("stroke-dasharray", s.dash);
    set("text-anchor", s.anchor);
    s.stroke_width = attribute(e, "stroke-width", s.stroke_width);
    s.font_size = attribute(e, "font-size", s.font_size);
    if (const auto it = e.attributes.find("font-weight"); it != e.attributes.end()) s.bold = it->second == "bold";
    const auto X = [&](double v) { return (s.dx + v) * k; };
    const auto Y = [&](double v) { return (s.dy + v) * k; };
    const auto points = [&]() {
      const std::vector<double> v = numbers(e.attributes.count("points") ? e.attributes.at("points") : "");
      std::vector<std::pair<double, double>> p;
      for (std::size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(X(v[i]), Y(v[i + 1]));
      return p;
    };
    if (e.name == "svg") {
      if (&e != &elements.front()) {
        s.dx += attribute(e, "x");
        s.dy += attribute(e, "y");
        const double w = attribute(e, "width"), h = attribute(e, "height");
        s.clip_x0 = std::max(s.clip_x0, s.dx * k), s.clip_y0 = std::max(s.clip_y0, s.dy * k);
        s.clip_x1 = std::min(s.clip_x1, (s.dx + w) * k), s.clip_y1 = std::min(s.clip_y1, (s.dy + h) * k);
      }
    } else if (e.name == "g" || e.name == "title") {
    } else if (e.name == "rect") {
      const double x = attribute(e, "x"), y = attribute(e, "y"), w = attribute(e, "width"), h = attribute(e, "height");
      const std::vector<std::pair<double, double>> corners = {{X(x), Y(y)}, {X(x + w), Y(y)}, {X(x + w), Y(y + h)}, {X(x), Y(y + h)}};
      canvas.fill(corners, s);
      std::vector<std::pair<double, double>> outline = corners;
      outline.push_back(corners.front());
      canvas.stroke(outline, s);
    } else if (e.name == "line") {
      canvas.stroke({{X(attribute(e, "x1")), Y(attribute(e, "y1"))}, {X(attribute(e, "x2")), Y(attribute(e, "y2"))}}, s);
    } else if (e.name == "polyline" || e.name == "polygon") {
      std::vector<std::pair<double, double>> p = points();
      if (e.name == "polygon") {
        canvas.fill(p, s);
        if (!p.empty()) p.push_back(p.front());
      } else {
        canvas.fill(p, s);  // a polyline's fill is the area it encloses; svg_plot's are "none"
      }
      canvas.stroke(p, s);
    } else if (e.name == "circle") {
      canvas.circle(X(attribute(e, "cx")), Y(attribute(e, "cy")), attribute(e, "r") * k, s);
    } else if (e.name == "text") {
      bool vertical = false;
      double x = attribute(e, "x"), y = attribute(e, "y");
      if (const auto it = e.attributes.find("transform"); it != e.attributes.end()) {
        const std::string& t = it->second;
        const std::size_t open = t.find("translate("), close = t.find(')');
        if (open != 0 || close == std::string::npos || t.substr(close + 1).find_first_not_of(' ') == std::string::npos ||
            t.substr(close + 1).find("rotate(-90)") == std::string::npos)
          throw InvalidArgument("SVG raster: unsupported transform '" + t + "'");
        const std::vector<double> v = numbers(t.substr(10, close - 10));
        if (v.size() != 2) throw InvalidArgument("SVG raster: unsupported transform '" + t + "'");
        x += v[0], y += v[1];
        vertical = true;
      }
      canvas.text(X(x), Y(y), e.text, s, vertical);
    } else {
      throw InvalidArgument("SVG raster: unsupported element <" + e.name + ">");
    }
    if (!e.self_closing) stack.push_back(s);
  }
  return std::move(canvas.image());
}

}  // namespace specshade
