# A sloping site with a thermocline (1530 m/s to 15 m,
# 1490 m/s from 25 m) over a bottom deepening from 30 m to 47 m (8.7 deg).
# `--model grt` times it with rays reflected off the tilted plane in 3-D
# (docs/grt.md, "A sloping bottom"); `image` refuses it (not isovelocity).
#   lblcheck trigger-study --scenario scenarios/examples/sloping_thermocline.yaml \
#       --model grt --direct-map -o out/sloping_thermocline
name: sloping_thermocline

water:
  sound_speed_profile:
    - {depth_m: 0, speed_mps: 1530}
    - {depth_m: 15, speed_mps: 1530}
    - {depth_m: 25, speed_mps: 1490}
    - {depth_m: 50, speed_mps: 1490}
  bathymetry:
    - {x_m: 0, y_m: 0, depth_m: 30}
    - {x_m: 100, y_m: 0, depth_m: 45}
    - {x_m: 0, y_m: 100, depth_m: 32}
    - {x_m: 100, y_m: 100, depth_m: 47}
surface_reflection: -1
bottom_reflection: 1

beacons:
  - {id: B1, x_m: 0, y_m: 0, z_m: 10}
  - {id: B2, x_m: 100, y_m: 0, z_m: 10}
  - {id: B3, x_m: 100, y_m: 100, z_m: 10}
  - {id: B4, x_m: 0, y_m: 100, z_m: 10}
turnaround_s: 0

receiver_grid: {x0_m: 0, y0_m: 0, x1_m: 100, y1_m: 100, nx: 10, ny: 8, depth_m: 10}
trigger_levels: [0.005, 0.01, 0.013]
max_bounces: 10
