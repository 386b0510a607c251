#include "render/map_image.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/movers.hpp"

namespace gpmppi::render {

struct MapImage::Impl {
  View view;
  int width = 0, height = 0;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;

  double px(double x) const { return (x - view.min_x) * view.pixels_per_meter; }
  double py(double y) const { return (view.max_y - y) * view.pixels_per_meter; }
  void set(const Color& c) const { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }
};

View view_of(const sim::World& world, double margin, double pixels_per_meter,
             const std::vector<std::array<double, 2>>& also) {
  sim::Bounds b = sim::bounds(world);
  for (const auto& p : also) {
    b.min_x = std::min(b.min_x, p[0]);
    b.min_y = std::min(b.min_y, p[1]);
    b.max_x = std::max(b.max_x, p[0]);
    b.max_y = std::max(b.max_y, p[1]);
  }
  // The caption band must not hide the world's top edge (Maze #1's north wall at 20 px/m).
  const double band = kTitleBandPixels / pixels_per_meter;
  return {b.min_x - margin, b.min_y - margin, b.max_x + margin, b.max_y + margin + band,
          pixels_per_meter};
}

MapImage::MapImage(const View& view) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.view = view;
  if (!(view.max_x > view.min_x && view.max_y > view.min_y && view.pixels_per_meter > 0)) {
    throw std::invalid_argument("render: the view must have a positive size");
  }
  m.width = static_cast<int>(std::ceil((view.max_x - view.min_x) * view.pixels_per_meter));
  m.height = static_cast<int>(std::ceil((view.max_y - view.min_y) * view.pixels_per_meter));
  if (m.width > 16384 || m.height > 16384) {
    throw std::invalid_argument("render: the picture would exceed 16384 pixels a side");
  }
  m.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, m.width, m.height);
  m.cr = cairo_create(m.surface);
  cairo_set_source_rgb(m.cr, 1, 1, 1);
  cairo_paint(m.cr);
  // One grid line per metre, darker every 5 m.
  for (double x = std::ceil(view.min_x); x <= view.max_x; x += 1) {
    const bool major = std::fmod(std::abs(x), 5.0) < 1e-9;
    cairo_set_source_rgba(m.cr, 0, 0, 0, major ? 0.18 : 0.07);
    cairo_set_line_width(m.cr, 1);
    cairo_move_to(m.cr, m.px(x), 0);
    cairo_line_to(m.cr, m.px(x), m.height);
    cairo_stroke(m.cr);
  }
  for (double y = std::ceil(view.min_y); y <= view.max_y; y += 1) {
    const bool major = std::fmod(std::abs(y), 5.0) < 1e-9;
    cairo_set_source_rgba(m.cr, 0, 0, 0, major ? 0.18 : 0.07);
    cairo_move_to(m.cr, 0, m.py(y));
    cairo_line_to(m.cr, m.width, m.py(y));
    cairo_stroke(m.cr);
  }
}

MapImage::~MapImage() {
  cairo_destroy(impl_->cr);
  cairo_surface_destroy(impl_->surface);
}

void MapImage::draw_world(const sim::World& world) {
  Impl& m = *impl_;
  const double s = m.view.pixels_per_meter;
  m.set(colors::kObstacle);
  for (const sim::Box& b : world.boxes) {
    cairo_save(m.cr);
    cairo_translate(m.cr, m.px(b.x), m.py(b.y));
    cairo_rotate(m.cr, -b.yaw);
    cairo_rectangle(m.cr, -b.sx / 2 * s, -b.sy / 2 * s, b.sx * s, b.sy * s);
    cairo_fill(m.cr);
    cairo_restore(m.cr);
  }
  for (const sim::Cylinder& c : world.cylinders) {
    cairo_arc(m.cr, m.px(c.x), m.py(c.y), c.radius * s, 0, 2 * M_PI);
    cairo_fill(m.cr);
  }
  for (const sim::Sphere& o : world.spheres) {
    cairo_arc(m.cr, m.px(o.x), m.py(o.y), o.radius * s, 0, 2 * M_PI);
    cairo_fill(m.cr);
  }
}

void MapImage::draw_movers(const sim::World& world, double t) {
  Impl& m = *impl_;
  const double s = m.view.pixels_per_meter;
  const sim::Movers movers(world.movers);
  const double dash[] = {4, 3};
  for (std::size_t i = 0; i < movers.movers().size(); ++i) {
    const auto& corners = movers.paths()[i].corners();
    cairo_set_source_rgba(m.cr, colors::kMover.r, colors::kMover.g, colors::kMover.b, 0.6);
    cairo_set_line_width(m.cr, 1.5);
    cairo_set_dash(m.cr, dash, 2, 0);
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const double x = m.px(corners[k][0]), y = m.py(corners[k][1]);
      k == 0 ? cairo_move_to(m.cr, x, y) : cairo_line_to(m.cr, x, y);
    }
    cairo_stroke(m.cr);
    cairo_set_dash(m.cr, nullptr, 0, 0);
    const sim::Mover& o = movers.movers()[i];
    const sim::MoverPose p = movers.paths()[i].at(t);
    m.set(colors::kMover);
    cairo_save(m.cr);
    cairo_translate(m.cr, m.px(p.x), m.py(p.y));
    cairo_rotate(m.cr, -p.yaw);
    if (o.radius > 0) {
      cairo_arc(m.cr, 0, 0, o.radius * s, 0, 2 * M_PI);
    } else {
      cairo_rectangle(m.cr, -o.sx / 2 * s, -o.sy / 2 * s, o.sx * s, o.sy * s);
    }
    cairo_fill(m.cr);
    // Where it is heading.
    cairo_set_source_rgb(m.cr, 1, 1, 1);
    cairo_set_line_width(m.cr, 1.5);
    cairo_move_to(m.cr, 0, 0);
    cairo_line_to(m.cr, (o.radius > 0 ? o.radius : o.sx / 2) * s, 0);
    cairo_stroke(m.cr);
    cairo_restore(m.cr);
  }
}

void MapImage::draw_costmap(double origin_x, double origin_y, double resolution, int width,
                            int height, const std::uint8_t* cells) {
  Impl& m = *impl_;
  const double s = m.view.pixels_per_meter * resolution;
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      const std::uint8_t c = cells[static_cast<std::size_t>(j) * width + i];
      if (c == 0) continue;
      if (c == 255) {
        cairo_set_source_rgba(m.cr, 0.5, 0.5, 0.5, 0.15);
      } else if (c >= 253) {
        cairo_set_source_rgba(m.cr, 0.85, 0.05, 0.05, 0.55);
      } else {
        cairo_set_source_rgba(m.cr, 0.95, 0.6, 0.1, 0.10 + 0.4 * c / 252.0);
      }
      cairo_rectangle(m.cr, m.px(origin_x + i * resolution), m.py(origin_y + (j + 1) * resolution),
                      s, s);
      cairo_fill(m.cr);
    }
  }
}

void MapImage::draw_path(const std::vector<std::array<double, 2>>& xy, const std::vector<int>& mode,
                         double width_m) {
  Impl& m = *impl_;
  cairo_set_line_width(m.cr, std::max(1.5, width_m * m.view.pixels_per_meter));
  cairo_set_line_cap(m.cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t i = 1; i < xy.size(); ++i) {
    const bool subgoal = i - 1 < mode.size() && mode[i - 1] != 0;
    m.set(subgoal ? colors::kSubgoalPath : colors::kPath);
    cairo_move_to(m.cr, m.px(xy[i - 1][0]), m.py(xy[i - 1][1]));
    cairo_line_to(m.cr, m.px(xy[i][0]), m.py(xy[i][1]));
    cairo_stroke(m.cr);
  }
}

void MapImage::draw_path_colored(const std::vector<std::array<double, 2>>& xy, const Color& color,
                                 double width_m) {
  Impl& m = *impl_;
  if (xy.size() < 2) return;
  cairo_set_line_width(m.cr, std::max(1.5, width_m * m.view.pixels_per_meter));
  cairo_set_line_cap(m.cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(m.cr, CAIRO_LINE_JOIN_ROUND);
  m.set(color);
  cairo_move_to(m.cr, m.px(xy[0][0]), m.py(xy[0][1]));
  for (std::size_t i = 1; i < xy.size(); ++i) cairo_line_to(m.cr, m.px(xy[i][0]), m.py(xy[i][1]));
  cairo_stroke(m.cr);
}

void MapImage::draw_legend(const std::vector<std::pair<std::string, Color>>& entries) {
  Impl& m = *impl_;
  const double w = (m.view.max_x - m.view.min_x) * m.view.pixels_per_meter;
  cairo_select_font_face(m.cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(m.cr, 13);
  double y = 40;
  for (const auto& [label, color] : entries) {
    cairo_set_source_rgba(m.cr, 1, 1, 1, 0.85);
    cairo_rectangle(m.cr, w - 170, y - 13, 162, 18);
    cairo_fill(m.cr);
    m.set(color);
    cairo_rectangle(m.cr, w - 165, y - 8, 22, 6);
    cairo_fill(m.cr);
    cairo_set_source_rgb(m.cr, 0.1, 0.1, 0.1);
    cairo_move_to(m.cr, w - 137, y);
    cairo_show_text(m.cr, label.c_str());
    y += 20;
  }
}

void MapImage::draw_notes(const std::vector<std::string>& lines) {
  Impl& m = *impl_;
  cairo_select_font_face(m.cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(m.cr, 11);
  double widest = 0;
  for (const auto& line : lines) {
    cairo_text_extents_t e;
    cairo_text_extents(m.cr, line.c_str(), &e);
    widest = std::max(widest, e.x_advance);
  }
  const double top = m.height - 8 - 15.0 * static_cast<double>(lines.size());
  cairo_set_source_rgba(m.cr, 1, 1, 1, 0.85);
  cairo_rectangle(m.cr, 8, top - 4, widest + 12, 15.0 * static_cast<double>(lines.size()) + 6);
  cairo_fill(m.cr);
  cairo_set_source_rgb(m.cr, 0.1, 0.1, 0.1);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    cairo_move_to(m.cr, 14, top + 10 + 15.0 * static_cast<double>(i));
    cairo_show_text(m.cr, lines[i].c_str());
  }
}

void MapImage::draw_pose(double x, double y, double yaw, const Color& color,
                         const std::string& label) {
  Impl& m = *impl_;
  const double r = std::max(5.0, 0.3 * m.view.pixels_per_meter);
  m.set(color);
  cairo_arc(m.cr, m.px(x), m.py(y), r, 0, 2 * M_PI);
  cairo_fill(m.cr);
  cairo_set_source_rgb(m.cr, 1, 1, 1);
  cairo_set_line_width(m.cr, 2);
  cairo_move_to(m.cr, m.px(x), m.py(y));
  cairo_line_to(m.cr, m.px(x) + r * std::cos(yaw), m.py(y) - r * std::sin(yaw));
  cairo_stroke(m.cr);
  m.set(color);
  cairo_select_font_face(m.cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(m.cr, std::max(11.0, r * 1.2));
  cairo_move_to(m.cr, m.px(x) + r * 1.3, m.py(y) - r * 0.6);
  cairo_show_text(m.cr, label.c_str());
}

void MapImage::draw_points(const std::vector<std::array<double, 2>>& xy, const Color& color,
                           double radius_m) {
  Impl& m = *impl_;
  m.set(color);
  const double r = std::max(2.5, radius_m * m.view.pixels_per_meter);
  for (const auto& p : xy) {
    cairo_arc(m.cr, m.px(p[0]), m.py(p[1]), r, 0, 2 * M_PI);
    cairo_fill(m.cr);
  }
}

void MapImage::draw_title(const std::string& text) {
  Impl& m = *impl_;
  cairo_set_source_rgba(m.cr, 1, 1, 1, 0.8);
  cairo_rectangle(m.cr, 0, 0, m.width, kTitleBandPixels);
  cairo_fill(m.cr);
  cairo_set_source_rgb(m.cr, 0, 0, 0);
  cairo_select_font_face(m.cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(m.cr, 15);
  cairo_move_to(m.cr, 8, 18);
  cairo_show_text(m.cr, text.c_str());
}

void MapImage::save_png(const std::string& path) const {
  cairo_surface_flush(impl_->surface);
  if (cairo_surface_write_to_png(impl_->surface, path.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("render: cannot write " + path);
  }
}

void contact_sheet(const std::vector<std::string>& pngs, int columns, int tile_width,
                   const std::string& out) {
  std::vector<cairo_surface_t*> tiles;
  auto release = [&] {
    for (cairo_surface_t* t : tiles) cairo_surface_destroy(t);
  };
  int tile_height = 1;
  for (const std::string& path : pngs) {
    cairo_surface_t* t = cairo_image_surface_create_from_png(path.c_str());
    tiles.push_back(t);
    if (cairo_surface_status(t) != CAIRO_STATUS_SUCCESS) {
      release();
      throw std::runtime_error("render: cannot read " + path);
    }
    const double scale = static_cast<double>(tile_width) / cairo_image_surface_get_width(t);
    tile_height = std::max(tile_height,
                           static_cast<int>(std::ceil(cairo_image_surface_get_height(t) * scale)));
  }
  columns =
      std::max(1, std::min<int>(columns, static_cast<int>(std::max<std::size_t>(1, pngs.size()))));
  const int rows = (static_cast<int>(pngs.size()) + columns - 1) / columns;
  cairo_surface_t* sheet = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, columns * tile_width,
                                                      std::max(1, rows) * tile_height);
  cairo_t* cr = cairo_create(sheet);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const double scale = static_cast<double>(tile_width) / cairo_image_surface_get_width(tiles[i]);
    cairo_save(cr);
    cairo_translate(cr, static_cast<double>(static_cast<int>(i) % columns * tile_width),
                    static_cast<double>(static_cast<int>(i) / columns * tile_height));
    cairo_scale(cr, scale, scale);
    cairo_set_source_surface(cr, tiles[i], 0, 0);
    cairo_paint(cr);
    cairo_restore(cr);
  }
  cairo_destroy(cr);
  const bool ok = cairo_surface_write_to_png(sheet, out.c_str()) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(sheet);
  release();
  if (!ok) throw std::runtime_error("render: cannot write " + out);
}

}  // namespace gpmppi::render
