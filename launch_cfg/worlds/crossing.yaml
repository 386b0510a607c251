# A crossing: the robot drives 12 m from west to east between four posts, while a person crosses
# its way at 1 m/s, a cart at 0.6 m/s the other way, and a second person walks a loop about the
# goal's side. Poses [m, rad], sizes [m], speeds [m/s].
name: crossing
cylinders:
  - {name: post0, x: -3, y: 3, z: 1, radius: 0.15, length: 2}
  - {name: post1, x: -3, y: -3, z: 1, radius: 0.15, length: 2}
  - {name: post2, x: 3, y: 3, z: 1, radius: 0.15, length: 2}
  - {name: post3, x: 3, y: -3, z: 1, radius: 0.15, length: 2}
movers:
  - {name: person0, radius: 0.25, height: 1.7, motion: segment, points: [[-1.5, -4], [-1.5, 4]], speed: 1.0}
  - {name: cart0, size: [1.0, 0.6], height: 1.0, motion: segment, points: [[1.5, 4], [1.5, -4]], speed: 0.6}
  - {name: person1, radius: 0.25, height: 1.7, motion: loop, points: [[3.5, -2], [4.5, -2], [4.5, 2], [3.5, 2]], speed: 0.8}
