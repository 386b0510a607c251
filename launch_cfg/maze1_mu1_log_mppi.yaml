# Maze #1 MU1, log_mppi, in lockstep (--mode realtime for wall-clock time);
# split without --composed. Made by gpmppi (tools/gpmppi/missions/).

mode: lockstep
processes:
  - name: nav
    components:
      - type: costmap
        params: {resolution: 0.05, size_cells: 200}
      - type: planner
        params: {controller: log_mppi, seed: 1}
  - name: sim
    components:
      - type: sim
        params:
          world: worlds/maze1.yaml
          start: [-5, -8, 60deg]
          goal: [4, 4, 45deg]
          seed: 1
          time_limit: 120
          stuck_time: 30
          exit_on_end: true
          progress: true
  - name: recorder
    components:
      - type: recorder
        params: {output: ../out/maze1_mu1_log_mppi.mcap}
