name: deep-beacon
water: {depth_m: 20, sound_speed_mps: 1535}
beacons:
  - {id: B1, x_m: 0, y_m: 0, z_m: 10}
  - {id: B2, x_m: 100, y_m: 0, z_m: 10}
  - {id: B3, x_m: 100, y_m: 100, z_m: 25}
