#include "render/map_image.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "test_dir.hpp"

namespace gpmppi::render {
namespace {

// The colour of the pixel at world (x, y) of a PNG drawn with view v.
std::array<int, 3> pixel(const std::string& png, const View& v, double x, double y) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  const int px = static_cast<int>((x - v.min_x) * v.pixels_per_meter);
  const int py = static_cast<int>((v.max_y - y) * v.pixels_per_meter);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  const auto* p = reinterpret_cast<const std::uint32_t*>(data + py * stride) + px;
  std::array<int, 3> rgb{static_cast<int>((*p >> 16) & 255), static_cast<int>((*p >> 8) & 255),
                         static_cast<int>(*p & 255)};
  cairo_surface_destroy(s);
  return rgb;
}

// Colours within 3 of each channel (cairo rounds its premultiplied values).
::testing::AssertionResult near(const std::array<int, 3>& got, const Color& want) {
  const int w[3] = {static_cast<int>(want.r * 255 + 0.5), static_cast<int>(want.g * 255 + 0.5),
                    static_cast<int>(want.b * 255 + 0.5)};
  for (int i = 0; i < 3; ++i) {
    if (std::abs(got[i] - w[i]) > 3) {
      return ::testing::AssertionFailure() << "got " << got[0] << "," << got[1] << "," << got[2]
                                           << " want " << w[0] << "," << w[1] << "," << w[2];
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(MapImage, DrawsObstaclesPathAndMarkersWhereTheyAre) {
  sim::World w;
  w.boxes.push_back({"wall", 2, 0, 1, M_PI / 2, 4, 0.4, 2});  // turned: spans y in [-2, 2]
  w.cylinders.push_back({"post", -2, 2, 0.5, 0.5, 1});
  const View v{-5, -5, 5, 5, 20};
  MapImage image(v);
  image.draw_world(w);
  image.draw_path({{-4, -4}, {-4, 4}}, {0}, 0.3);
  image.draw_path({{4, -4}, {4, 4}}, {1}, 0.3);
  image.draw_pose(0, -4, 0, colors::kGoal, "goal");
  const std::string png = (testing::test_dir("gpmppi_map_test") / "map.png").string();
  image.save_png(png);

  EXPECT_TRUE(near(pixel(png, v, 2, 1.5), colors::kObstacle));        // inside the turned wall
  EXPECT_TRUE(near(pixel(png, v, 2.6, 1.5), {1, 1, 1}));              // beside it: white
  EXPECT_TRUE(near(pixel(png, v, -2, 2.3), colors::kObstacle));       // inside the post
  EXPECT_TRUE(near(pixel(png, v, -4.02, 0.5), colors::kPath));        // goal-directed path
  EXPECT_TRUE(near(pixel(png, v, 4.02, 0.5), colors::kSubgoalPath));  // subgoal path
  EXPECT_TRUE(near(pixel(png, v, 0.1, -4.1), colors::kGoal));         // the goal marker
}

TEST(MapImage, RefusesAnEmptyView) {
  EXPECT_THROW(MapImage(View{0, 0, 0, 1, 20}), std::invalid_argument);
}

}  // namespace
}  // namespace gpmppi::render
