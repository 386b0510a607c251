#include "render/chart.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gpmppi::render {

void Chart::save_png(const std::string& path, int width, int height) const {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(surface);
  const double left = 60, right = 150, top = 30, bottom = 40;
  const double pw = width - left - right, ph = height - top - bottom;
  auto px = [&](double x) { return left + (x - min_x) / (max_x - min_x) * pw; };
  auto py = [&](double y) { return top + (max_y - y) / (max_y - min_y) * ph; };
  auto set = [&](const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); };
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (const auto& s : shaded) {
    set(shade);
    cairo_rectangle(cr, px(s[0]), top, px(s[1]) - px(s[0]), ph);
    cairo_fill(cr);
  }
  // Axes and a tick every "nice" step.
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 11);
  auto nice = [](double span) {
    const double raw = span / 6, p = std::pow(10, std::floor(std::log10(raw)));
    return raw / p < 2 ? 2 * p : raw / p < 5 ? 5 * p : 10 * p;
  };
  char text[64];
  for (double x = std::ceil(min_x / nice(max_x - min_x)) * nice(max_x - min_x); x <= max_x + 1e-9;
       x += nice(max_x - min_x)) {
    std::snprintf(text, sizeof text, "%g", x);
    cairo_move_to(cr, px(x) - 8, top + ph + 15);
    cairo_show_text(cr, text);
  }
  for (double y = std::ceil(min_y / nice(max_y - min_y)) * nice(max_y - min_y); y <= max_y + 1e-9;
       y += nice(max_y - min_y)) {
    std::snprintf(text, sizeof text, "%g", y);
    cairo_move_to(cr, left - 35, py(y) + 4);
    cairo_show_text(cr, text);
    cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.15);
    cairo_move_to(cr, left, py(y));
    cairo_line_to(cr, left + pw, py(y));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  }
  cairo_move_to(cr, left + pw / 2 - 20, height - 8);
  cairo_show_text(cr, x_label.c_str());
  cairo_move_to(cr, 8, top - 10);
  cairo_show_text(cr, y_label.c_str());
  cairo_set_font_size(cr, 14);
  cairo_move_to(cr, left, 18);
  cairo_show_text(cr, title.c_str());

  cairo_save(cr);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_clip(cr);
  for (const auto& [y, style] : hlines) {
    set(style.color);
    const double dash[] = {6, 4};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, left, py(y));
    cairo_line_to(cr, left + pw, py(y));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
  for (const auto& s : series) {
    if (s.xy.size() < 2) continue;
    set(s.color);
    cairo_set_line_width(cr, 1.6);
    cairo_move_to(cr, px(s.xy[0][0]), py(s.xy[0][1]));
    for (const auto& p : s.xy) cairo_line_to(cr, px(p[0]), py(p[1]));
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  // Legend on the right.
  cairo_set_font_size(cr, 12);
  double ly = top + 12;
  auto entry = [&](const std::string& label, const Color& c, bool box) {
    set(c);
    if (box) {
      cairo_rectangle(cr, left + pw + 12, ly - 9, 20, 10);
      cairo_fill(cr);
    } else {
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, left + pw + 12, ly - 4);
      cairo_line_to(cr, left + pw + 32, ly - 4);
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, left + pw + 38, ly);
    cairo_show_text(cr, label.c_str());
    ly += 18;
  };
  for (const auto& s : series) entry(s.label, s.color, false);
  for (const auto& [y, style] : hlines) entry(style.label, style.color, false);
  if (!shade_label.empty()) entry(shade_label, shade, true);

  cairo_destroy(cr);
  const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot write " + path);
}

}  // namespace gpmppi::render
