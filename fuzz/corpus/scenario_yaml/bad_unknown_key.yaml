name: typo
water: {depth_m: 20, sound_speed_mps: 1535}
beacons:
  - {id: B1, x_m: 0, y_m: 0, z_m: 10}
trigger_level: [0.01]
