# The paper's square with a fifth beacon at the middle of the south side: a
# valid layout (the ABI carries up to 16 beacons) for the tests of a sweep
# whose estimator cannot be created for 5 or more beacons. Format:
# docs/scenario-format.md.
name: five-beacons

water: {depth_m: 20, sound_speed_mps: 1535}
surface_reflection: -1
bottom_reflection: 1

beacons:
  - {id: B1, x_m: 0, y_m: 0, z_m: 10}
  - {id: B2, x_m: 100, y_m: 0, z_m: 10}
  - {id: B3, x_m: 100, y_m: 100, z_m: 10}
  - {id: B4, x_m: 0, y_m: 100, z_m: 10}
  - {id: B5, x_m: 50, y_m: 0, z_m: 10}

turnaround_s: 0

signal:
  frequency_hz: 12000
  duration_s: 0.01
  ramp_cycles: 3
  sample_rate_hz: 192000
  source_level: 1
  receiver_sensitivity: 1

receiver_grid:
  x0_m: 0
  y0_m: 0
  x1_m: 100
  y1_m: 100
  nx: 10
  ny: 8
  depth_m: 10
  cell_centred: true

trigger_levels: [0.005]
max_bounces: 10
