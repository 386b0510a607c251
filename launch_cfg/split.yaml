# The same components as composed.yaml, one process each (data-sharing zero-copy across processes).
domain_id: 0
mode: realtime
processes:
  - name: source
    restart: on-failure
    components:
      - {type: cloud_source, params: {rate_hz: 10, points: 28800}}
  - name: follower
    restart: on-failure
    components:
      - {type: cloud_follower, params: {gain: 0.5}}
