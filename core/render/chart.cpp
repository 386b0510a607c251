#include "render/chart.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gpmppi::render {

namespace {

// The plot area of a chart in pixels, and its data-to-pixel mapping.
struct Frame {
  const Chart& chart;
  cairo_t* cr;
  double left, top, pw, ph;

  double px(double x) const { return left + (x - chart.min_x) / (chart.max_x - chart.min_x) * pw; }
  double py(double y) const { return top + (chart.max_y - y) / (chart.max_y - chart.min_y) * ph; }
  void set(const Color& c) const { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }
};

// A tick step of 2, 5 or 10 times a power of ten, some six to a span.
double nice(double span) {
  const double raw = span / 6, p = std::pow(10, std::floor(std::log10(raw)));
  return raw / p < 2 ? 2 * p : raw / p < 5 ? 5 * p : 10 * p;
}

// The frame, its ticks and grid lines, the axis labels and the title.
void draw_axes(const Frame& f, int height) {
  const Chart& c = f.chart;
  cairo_t* cr = f.cr;
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, f.left, f.top, f.pw, f.ph);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  char text[64];
  const double step_x = nice(c.max_x - c.min_x), step_y = nice(c.max_y - c.min_y);
  for (double x = std::ceil(c.min_x / step_x) * step_x; x <= c.max_x + 1e-9; x += step_x) {
    std::snprintf(text, sizeof text, "%g", x);
    cairo_move_to(cr, f.px(x) - 8, f.top + f.ph + 15);
    cairo_show_text(cr, text);
  }
  for (double y = std::ceil(c.min_y / step_y) * step_y; y <= c.max_y + 1e-9; y += step_y) {
    std::snprintf(text, sizeof text, "%g", y);
    cairo_move_to(cr, f.left - 35, f.py(y) + 4);
    cairo_show_text(cr, text);
    cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.15);
    cairo_move_to(cr, f.left, f.py(y));
    cairo_line_to(cr, f.left + f.pw, f.py(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  }
  cairo_move_to(cr, f.left + f.pw / 2 - 20, height - 8);
  cairo_show_text(cr, c.x_label.c_str());
  cairo_move_to(cr, 8, f.top - 10);
  cairo_show_text(cr, c.y_label.c_str());
  cairo_set_font_size(cr, 14);
  cairo_move_to(cr, f.left, 18);
  cairo_show_text(cr, c.title.c_str());
}

// The dashed horizontal lines and the series, clipped to the plot area.
void draw_data(const Frame& f) {
  cairo_t* cr = f.cr;
  cairo_save(cr);
  cairo_rectangle(cr, f.left, f.top, f.pw, f.ph);
  cairo_clip(cr);
  for (const auto& [y, style] : f.chart.hlines) {
    f.set(style.color);
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, f.left, f.py(y));
    cairo_line_to(cr, f.left + f.pw, f.py(y));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (const auto& s : f.chart.series) {
    if (s.xy.size() < 2) continue;
    f.set(s.color);
    cairo_set_line_width(cr, 1.6);
    cairo_move_to(cr, f.px(s.xy[0][0]), f.py(s.xy[0][1]));
    for (const auto& p : s.xy) cairo_line_to(cr, f.px(p[0]), f.py(p[1]));
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

// The legend, right of the plot area: series, lines, then the shade.
void draw_legend(const Frame& f) {
  cairo_t* cr = f.cr;
  cairo_set_font_size(cr, 12);
  const double x = f.left + f.pw;
  double ly = f.top + 12;
  auto entry = [&](const std::string& label, const Color& c, bool box) {
    f.set(c);
    if (box) {
      cairo_rectangle(cr, x + 12, ly - 9, 20, 10);
      cairo_fill(cr);
    } else {
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, x + 12, ly - 4);
      cairo_line_to(cr, x + 32, ly - 4);
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, x + 38, ly);
    cairo_show_text(cr, label.c_str());
    ly += 18;
  };
  for (const auto& s : f.chart.series) entry(s.label, s.color, false);
  for (const auto& [y, style] : f.chart.hlines) entry(style.label, style.color, false);
  if (!f.chart.shade_label.empty()) entry(f.chart.shade_label, f.chart.shade, true);
}

}  // namespace

void Chart::save_png(const std::string& path, int width, int height) const {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(surface);
  const double left = 60, right = 150, top = 30, bottom = 40;
  const Frame frame{*this, cr, left, top, width - left - right, height - top - bottom};
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (const auto& s : shaded) {
    frame.set(shade);
    cairo_rectangle(cr, frame.px(s[0]), top, frame.px(s[1]) - frame.px(s[0]), frame.ph);
    cairo_fill(cr);
  }
  draw_axes(frame, height);
  draw_data(frame);
  draw_legend(frame);
  cairo_destroy(cr);
  const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write " + path);
}

}  // namespace gpmppi::render
