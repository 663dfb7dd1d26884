# A replay file: a small scenario with recorded pings, in the form a sweep or
# the fuzzer writes a reproducer. Used by the scenario CLI tests.
name: replay-example
water:
  depth_m: 30
  sound_speed_profile:
    - {depth_m: 0, speed_mps: 1500}
    - {depth_m: 15, speed_mps: 1495}
    - {depth_m: 30, speed_mps: 1490}
beacons:
  - {id: B1, x_m: 0, y_m: 0, z_m: 29}
  - {id: B2, x_m: 200, y_m: 0, z_m: 29}
  - {id: B3, x_m: 200, y_m: 200, z_m: 29}
turnaround_s: 0.01
estimator:
  spec: builtin:reference
  options: {max_iterations: 20}
pings:
  - {t_s: 0, twtt_s: [0.1, 0.2, null], depth_m: 10, true_m: [50, 50, 10], note: "B3 silent"}
  - {t_s: 2, twtt_s: [0.11, .nan, .inf], prior_m: [52, 50, 10]}
