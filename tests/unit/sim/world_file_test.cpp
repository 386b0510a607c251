#include "sim/world_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "test_dir.hpp"

namespace gpmppi::sim {
namespace {

namespace fs = std::filesystem;

const std::string kWorlds = GPMPPI_TEST_DATA_DIR "/worlds";

std::string write(const std::string& name, const std::string& text) {
  const fs::path dir = testing::test_dir("gpmppi_world_test");
  std::ofstream(dir / name) << text;
  return (dir / name).string();
}

std::string error_of(const std::string& path) {
  try {
    load_world(path);
  } catch (const WorldError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldFile, Maze1SdfHas23WallsWhereTheStateBlockSays) {
  const std::string path = kWorlds + "/maze1.world";
  const World w = load_world(path);
  int walls = 0;
  for (const Box& b : w.boxes) walls += b.name.rfind("grey_wall", 0) == 0;
  EXPECT_EQ(walls, 23);
  EXPECT_EQ(w.boxes.size(), 24u);  // and the unit box
  EXPECT_EQ(w.cylinders.size(), 13u);
  EXPECT_EQ(w.spheres.size(), 1u);
  // The saved state moved this wall from its authored pose (0 0 1.4) to here.
  const Box* wall = nullptr;
  for (const Box& b : w.boxes) {
    if (b.name == "grey_wall_15_clone_0_clone_2_clone") wall = &b;
  }
  ASSERT_NE(wall, nullptr);
  EXPECT_DOUBLE_EQ(wall->x, 9.9147);
  EXPECT_DOUBLE_EQ(wall->y, -2.48575);
  EXPECT_DOUBLE_EQ(wall->z, 1.4);
  EXPECT_DOUBLE_EQ(wall->yaw, 1.57141);
  EXPECT_DOUBLE_EQ(wall->sx, 15);
  EXPECT_DOUBLE_EQ(wall->sy, 0.2);
  EXPECT_DOUBLE_EQ(wall->sz, 2.8);
}

TEST(WorldFile, SdfStatePosesWinAndCollisionPosesCompose) {
  const std::string path = write("state.world", R"(<?xml version="1.0"?>
<sdf version="1.7"><world name="w">
  <model name="a"><pose>1 0 0 0 0 1.5707963267948966</pose>
    <link name="link"><pose>1 0 0 0 0 0</pose>
      <collision name="c"><pose>0 0 0.5 0 0 0</pose>
        <geometry><box><size>1 2 1</size></box></geometry></collision></link></model>
  <model name="b"><link name="link"><collision name="c">
        <geometry><cylinder><radius>0.3</radius><length>2</length></cylinder></geometry>
      </collision></link></model>
  <state world_name="w"><model name="b"><pose>5 5 0 0 0 0</pose>
    <link name="link"><pose>5 6 1 0 0 0</pose></link></model></state>
</world></sdf>)");
  const World w = load_world(path);
  ASSERT_EQ(w.boxes.size(), 1u);
  EXPECT_NEAR(w.boxes[0].x, 1, 1e-12);  // model at x 1 turned 90 deg: the link's +x is world +y
  EXPECT_NEAR(w.boxes[0].y, 1, 1e-12);
  EXPECT_NEAR(w.boxes[0].z, 0.5, 1e-12);
  ASSERT_EQ(w.cylinders.size(), 1u);
  EXPECT_DOUBLE_EQ(w.cylinders[0].x, 5);
  EXPECT_DOUBLE_EQ(w.cylinders[0].y, 6);
  EXPECT_DOUBLE_EQ(w.cylinders[0].z, 1);
}

TEST(WorldFile, SdfWithAMeshIsRefusedNamingTheModel) {
  const std::string path = write("mesh.world", R"(<sdf version="1.7"><world name="w">
  <model name="tree"><link name="link"><collision name="c"><geometry><mesh><uri>t.dae</uri></mesh>
  </geometry></collision></link></model></world></sdf>)");
  EXPECT_EQ(error_of(path),
            path + ": model tree: geometry <mesh> must be box, cylinder, sphere or plane");
}

TEST(WorldFile, Forest1TreeTableHas500Trunks) {
  const std::string path = kWorlds + "/forest1_trees.csv";
  const World w = load_world(path);
  EXPECT_EQ(w.cylinders.size(), 500u);
  EXPECT_EQ(w.cylinders[0].name, "tree0");
  EXPECT_DOUBLE_EQ(w.cylinders[0].x, -10.5518);
  EXPECT_DOUBLE_EQ(w.cylinders[0].radius, 0.2249);
}

TEST(WorldFile, ProjectWorldsLoad) {
  const World maze = load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/maze1.yaml");
  EXPECT_EQ(maze.boxes.size(), 24u);
  EXPECT_EQ(maze.cylinders.size(), 13u);
  const World forest =
      load_world(std::string(GPMPPI_SOURCE_DIR) + "/launch_cfg/worlds/forest1.yaml");
  EXPECT_EQ(forest.cylinders.size(), 500u);
}

TEST(WorldFile, YamlRoundTrip) {
  World w;
  w.name = "rt";
  w.boxes.push_back({"b", 1.25, -2, 0.5, 0.3, 1, 2, 1});
  w.cylinders.push_back({"c", 3, 4, 1, 0.25, 2});
  w.spheres.push_back({"s", -1, -1, 0.5, 0.5});
  const std::string path = (testing::test_dir("gpmppi_world_test") / "rt.yaml").string();
  save_world_yaml(w, path);
  const World r = load_world(path);
  EXPECT_EQ(r.name, "rt");
  ASSERT_EQ(r.boxes.size(), 1u);
  EXPECT_EQ(r.boxes[0].name, "b");
  EXPECT_DOUBLE_EQ(r.boxes[0].x, 1.25);
  EXPECT_DOUBLE_EQ(r.boxes[0].yaw, 0.3);
  EXPECT_DOUBLE_EQ(r.cylinders[0].radius, 0.25);
  EXPECT_DOUBLE_EQ(r.spheres[0].z, 0.5);
}

TEST(WorldFile, BadInputNamesTheFileAndTheElement) {
  const std::string neg =
      write("neg.yaml", "boxes:\n  - {name: w, x: 0, y: 0, size: [1, -2, 1]}\n");
  EXPECT_EQ(error_of(neg), neg + ":2: box w.size_y (-2) must be > 0");
  const std::string nan =
      write("nan.yaml", "cylinders:\n  - {name: p, x: .nan, y: 0, radius: 1, length: 1}\n");
  EXPECT_EQ(error_of(nan), nan + ":2: cylinder p.x (nan) must be finite");
  const std::string shape = write("shape.yaml", "name: x\ncones:\n  - {x: 1}\n");
  EXPECT_EQ(error_of(shape),
            shape + ":2: unknown shape (cones): must be boxes, cylinders, spheres or movers");
  const std::string field =
      write("field.yaml", "spheres:\n  - {name: s, x: 0, y: 0, radius: 1, colour: red}\n");
  EXPECT_EQ(error_of(field), field + ":2: spheres[0] (s).colour is not a field of this shape");
  const std::string missing = "/nonexistent/world.yaml";
  EXPECT_EQ(error_of(missing), missing + ": no such world file");
  const std::string text =
      write("text.yaml", "boxes:\n  - {name: w, x: left, y: 0, size: [1, 1, 1]}\n");
  EXPECT_EQ(error_of(text), text + ":2: boxes[0] (w).x (left) must be a number");
}

}  // namespace
}  // namespace gpmppi::sim
