# Makes tests/data/gp_mppi_rm_mu1_1s.mcap, the playback regression fixture: the first second of
# GP-MPPI RM on Maze #1 MU1 in lockstep (as launch_cfg/maze1_mu1_gp_mppi_rm.yaml), the sim's
# inputs to the stack and the stack's outputs. After a change that is meant to change what the
# stack does, make it again and say why in the commit. Record it with the default (portable,
# x86-64-v3) build: its bytes then hold on every CPU of that level (docs/design.md, Determinism).
#   build/tools/gpmppi/gpmppi launch tests/data/record_fixture.yaml --composed -d 9 --transport loopback
mode: lockstep
processes:
  - name: nav
    components:
      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}
      - {type: planner, params: {controller: gp_mppi_rm}}
  - name: perception
    components:
      - {type: perception, params: {inducing_points: 400, mode: fixed}}
  - name: sim
    components:
      - type: sim
        params: {world: ../../launch_cfg/worlds/maze1.yaml, start: [-5, -8, 60deg],
                 goal: [4, 4, 45deg], time_limit: 1.0, exit_on_end: true}
  - name: recorder
    components:
      - type: recorder
        params: {output: gp_mppi_rm_mu1_1s.mcap, ros2_types: false,
                 topics: /gpmppi/goal /gpmppi/clock /gpmppi/odom /gpmppi/points /gpmppi/costmap
                         /gpmppi/subgoal /cmd_vel}
