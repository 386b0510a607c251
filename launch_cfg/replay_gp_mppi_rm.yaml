# The stack of maze1_mu1_gp_mppi_rm.yaml without the sim, for a recorded run played back into it:
#   gpmppi launch launch_cfg/replay_gp_mppi_rm.yaml --composed -d 7 &
#   gpmppi play out/maze1_mu1_gp_mppi_rm.mcap --lockstep -d 7 \
#       --topics /gpmppi/goal /gpmppi/clock /gpmppi/odom /gpmppi/points
# Its outputs go to out/replay_gp_mppi_rm.mcap; in lockstep they equal the recorded ones.
mode: lockstep
processes:
  - name: nav
    components:
      - {type: costmap, params: {resolution: 0.05, size_cells: 200}}
      - {type: planner, params: {controller: gp_mppi_rm}}
  - name: perception
    components:
      - {type: perception, params: {inducing_points: 400, mode: fixed}}
  - name: recorder
    components:
      - type: recorder
        params: {output: ../out/replay_gp_mppi_rm.mcap,
                 topics: /gpmppi/costmap /gpmppi/subgoal /cmd_vel /gpmppi/plan}
