# GP-MPPI in recovery mode on Maze #1, mission MU1, in lockstep: what `gpmppi run` (tools/run)
# runs, composed. Split (one process per entry) without --composed. The trajectory goes to out/.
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
                 time_limit: 120, stuck_time: 30, trajectory: ../out/gp_mppi_rm_maze1_mu1.csv,
                 exit_on_end: true, progress: true}
  - name: recorder
    components:
      - {type: recorder, params: {output: ../out/gp_mppi_rm_maze1_mu1.mcap}}
