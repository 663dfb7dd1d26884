# A four-beacon net surveyed in WGS-84 latitude and longitude, for the
# hand-made sample log harbour_outliers_gap.csv (docs/log-format.md).
name: harbour
water: {depth_m: 40, sound_speed_mps: 1500}
origin: {lat_deg: 43.28, lon_deg: 5.35}
beacons:
  - {id: N1, lat_deg: 43.28, lon_deg: 5.35, z_m: 38}
  - {id: N2, lat_deg: 43.28, lon_deg: 5.3561, z_m: 38}
  - {id: N3, lat_deg: 43.2845, lon_deg: 5.3561, z_m: 38}
  - {id: N4, lat_deg: 43.2845, lon_deg: 5.35, z_m: 38}
turnaround_s: 0.01
