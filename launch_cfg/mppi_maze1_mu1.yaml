# Plain MPPI on Maze #1, mission MU1, in lockstep: the local minimum of the paper's Table I.
mode: lockstep
processes:
  - name: nav
    components:
      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}
      - {type: planner, params: {controller: mppi, samples: 2528, horizon_steps: 180}}
  - name: sim
    components:
      - type: sim
        params: {world: worlds/maze1.yaml, start: [-5, -8, 60deg], goal: [4, 4, 45deg],
                 time_limit: 60, trajectory: ../out/mppi_maze1_mu1.csv, exit_on_end: true,
                 progress: true}
