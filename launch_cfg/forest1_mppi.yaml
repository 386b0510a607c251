# Forest #1, mppi, in lockstep (--mode realtime for wall-clock time);
# split without --composed. Made by gpmppi (tools/gpmppi/missions/).

mode: lockstep
processes:
  - name: nav
    components:
      - type: costmap
        params: {resolution: 0.05, size_cells: 200}
      - type: planner
        params: {controller: mppi, seed: 1}
  - name: sim
    components:
      - type: sim
        params:
          world: worlds/forest1.yaml
          start: [-5, -8, 0deg]
          goal: [20, 20, 45deg]
          seed: 1
          time_limit: 120
          stuck_time: 30
          exit_on_end: true
          progress: true
  - name: recorder
    components:
      - type: recorder
        params: {output: ../out/forest1_mppi.mcap}
