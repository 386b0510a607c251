# The demo stack, every component in one process (intra-process zero-copy).
domain_id: 0
mode: realtime
processes:
  - name: demo
    components:
      - {type: cloud_source, params: {rate_hz: 10, points: 28800}}
      - {type: cloud_follower, params: {gain: 0.5}}
