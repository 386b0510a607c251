# Maze #1 of the paper, from tests/data/worlds/maze1.world (its saved-state poses) by `gpmppi world convert`.
# gpmppi world: primitives on the ground plane z = 0; poses [m, rad], sizes [m]
name: maze1
boxes:
  - {name: grey_wall_5_clone_clone_0_clone_1_clone_0, x: 6.02291, y: 4.49574, z: 1.4, yaw: 1.57141, size: [5, 0.2, 2.8]}
  - {name: grey_wall_4_clone_0_clone_clone_0_clone_clone_clone_0_clone, x: -2.10783, y: -0.018559, z: 1.4, yaw: 1.57141, size: [4, 0.2, 2.8]}
  - {name: grey_wall_5_clone_clone_0_clone_1_clone_0_clone, x: 1.0863, y: 4.4302, z: 1.4, yaw: 1.57141, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_2, x: 3.64905, y: 2.04661, z: 1.4, yaw: -0.000612, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_clone, x: 9.88535, y: 5.54473, z: 1.4, yaw: 1.57141, size: [5, 0.2, 2.8]}
  - {name: grey_wall_15_clone_0_clone_clone_clone_clone, x: -2.50634, y: -9.87694, z: 1.4, yaw: 0.001488, size: [15, 0.2, 2.8]}
  - {name: grey_wall_15_clone_0_clone_clone_clone_clone_0, x: 2.39267, y: -9.88656, z: 1.4, yaw: 0.001488, size: [15, 0.2, 2.8]}
  - {name: grey_wall_15_clone_0_clone_2_clone, x: 9.9147, y: -2.48575, z: 1.4, yaw: 1.57141, size: [15, 0.2, 2.8]}
  - {name: grey_wall_15_clone_0_clone_2_clone_0, x: 9.90394, y: 2.70414, z: 1.4, yaw: 1.57141, size: [15, 0.2, 2.8]}
  - {name: grey_wall_15_clone_0_clone_clone_clone_clone_0_clone, x: -2.52981, y: 10.1104, z: 1.4, yaw: 0.001488, size: [15, 0.2, 2.8]}
  - {name: grey_wall_15_clone_0_clone_clone_clone_clone_0_clone_0, x: 2.50794, y: 10.1235, z: 1.4, yaw: 0.001488, size: [15, 0.2, 2.8]}
  - {name: grey_wall_15_clone_0_clone_2_clone_0_clone, x: -9.92522, y: 2.76873, z: 1.4, yaw: 1.57141, size: [15, 0.2, 2.8]}
  - {name: grey_wall_15_clone_0_clone_2_clone_0_clone_0, x: -9.91908, y: -2.49177, z: 1.4, yaw: 1.57141, size: [15, 0.2, 2.8]}
  - {name: grey_wall_5_clone_2_clone, x: 0.32589, y: -1.8798, z: 1.4, yaw: -0.000612, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_2_clone_clone_clone_clone_0, x: -7.48759, y: 4.95531, z: 1.4, yaw: -0.000612, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_2_clone_clone_clone_clone_0_clone, x: -1.30797, y: 7.04064, z: 1.4, yaw: -0.000612, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_2_clone_clone_clone_clone_0_clone_0, x: -1.00956, y: 2.06724, z: 1.4, yaw: -0.000612, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_2_clone_clone_clone_clone_0_clone_0_clone, x: -2.7865, y: 2.06074, z: 1.4, yaw: -0.000612, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_2_clone_clone_clone_clone_0_clone_2, x: 3.51988, y: -6.95953, z: 1.4, yaw: -0.000612, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_clone_0_clone_1_clone_0_clone_clone, x: 5.99099, y: -4.47829, z: 1.45569, yaw: 1.57141, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_2_clone_clone_clone_clone_0_clone_1_clone, x: -3.96034, y: -5.09216, z: 1.4, yaw: -0.000612, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_clone_0_clone_1_clone_0_clone_clone_clone, x: -6.4574, y: -3.49352, z: 1.4, yaw: 1.57141, size: [5, 0.2, 2.8]}
  - {name: grey_wall_5_clone_clone_0_clone_1_clone_0_clone_clone_clone_0, x: -6.4524, y: -4.81306, z: 1.4, yaw: 1.57141, size: [5, 0.2, 2.8]}
  - {name: unit_box, x: 3.60884, y: -4.63058, z: 0.499995, yaw: 0, size: [1, 1, 1]}
cylinders:
  - {name: unit_cylinder, x: 7.34807, y: -0.688016, z: 0.499993, radius: 0.5, length: 1}
  - {name: unit_cylinder_0, x: 8.84806, y: 4.9903, z: 0.499998, radius: 0.5, length: 1}
  - {name: unit_cylinder_1, x: 6.51794, y: 8.67324, z: 0.499993, radius: 0.5, length: 1}
  - {name: unit_cylinder_2, x: 1.14167, y: 1.42506, z: 0.499998, radius: 0.5, length: 1}
  - {name: unit_cylinder_3, x: -7.97121, y: 7.93793, z: 0.499998, radius: 0.5, length: 1}
  - {name: unit_cylinder_4, x: 5.41041, y: 4.70605, z: 0.499998, radius: 0.5, length: 1}
  - {name: unit_cylinder_5, x: -0.862842, y: 8.90553, z: 0.499992, radius: 0.5, length: 1}
  - {name: unit_cylinder_6, x: -8.15342, y: 3.18489, z: 0.499998, radius: 0.5, length: 1}
  - {name: unit_cylinder_7, x: -4.34463, y: 0.219704, z: 0.499992, radius: 0.5, length: 1}
  - {name: unit_cylinder_8, x: -9.01371, y: -2.93187, z: 0.499993, radius: 0.5, length: 1}
  - {name: unit_cylinder_9, x: 4.65001, y: -8.02428, z: 0.499997, radius: 0.5, length: 1}
  - {name: unit_cylinder_10, x: 8.51496, y: -5.97626, z: 0.499993, radius: 0.5, length: 1}
  - {name: unit_cylinder_11, x: -1.93027, y: -6.4811, z: 0.499997, radius: 0.5, length: 1}
spheres:
  - {name: unit_sphere, x: -0.731109, y: 5.05986, z: 0.5, radius: 0.5}
