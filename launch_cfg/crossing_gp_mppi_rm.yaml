# A crossing (worlds/crossing.yaml): people and a cart cross the way; gp_mppi_rm in lockstep with
# what is there for movers turned on (persist_scans: 10, mover_cost: 1000; docs/design.md,
# Movers). --mode realtime for wall-clock time; split without --composed.

mode: lockstep
processes:
  - name: nav
    components:
      - type: costmap
        params: {resolution: 0.05, size_cells: 200, persist_scans: 10}
      - type: planner
        params: {controller: gp_mppi_rm, seed: 1, mover_cost: 1000}
  - name: perception
    components:
      - type: perception
        params: {inducing_points: 400, mode: fixed}
  - name: sim
    components:
      - type: sim
        params:
          world: worlds/crossing.yaml
          start: [-6, 0, 0deg]
          goal: [6, 0, 0deg]
          seed: 1
          time_limit: 120
          stuck_time: 30
          exit_on_end: true
          progress: true
  - name: recorder
    components:
      - type: recorder
        params: {output: ../out/crossing_gp_mppi_rm.mcap}
