# The simulator and the costmap builder on Maze #1 in real time, split in two processes. The
# costmap process writes its OctoMap to out/maze1_map.bt on `kill -USR1 <launcher pid>` and on
# exit; open it with octovis.
mode: realtime
processes:
  - name: sim
    components:
      - type: sim
        params: {world: worlds/maze1.yaml, start: [-5, -8, 60deg], goal: [4, 4, 45deg]}
  - name: costmap
    components:
      - type: costmap
        params: {snapshot: ../out/maze1_map.bt}
