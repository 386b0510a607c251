# GP-MPPI in recovery mode on Maze #1, mission MU1, in lockstep: every component in its own process
# when split, all in one with --composed.
mode: lockstep
processes:
  - name: nav
    components:
      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}
      - {type: planner, params: {controller: gp_mppi_rm, samples: 2528, horizon_steps: 180}}
  - name: perception
    components:
      - {type: perception, params: {inducing_points: 400, mode: fixed}}
  - name: sim
    components:
      - type: sim
        params: {world: worlds/maze1.yaml, start: [-5, -8, 60deg], goal: [4, 4, 45deg],
                 time_limit: 120, stuck_time: 30, trajectory: /tmp/gp_rm_mu1.csv}
