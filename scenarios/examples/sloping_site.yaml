# A sloping site: the paper's 100 m square of beacons over a bottom that
# deepens from 14 m in the south-west to 28 m in the north-east (7 deg), in
# isovelocity water, so `--model image` times it through the wedge's images
# (and `--model grt`, whose 3-D rays give the same eigen-rays here).
# Where the direct path is out-triggered, per beacon:
#   lblcheck trigger-study --scenario scenarios/examples/sloping_site.yaml \
#       --model image --direct-map -o out/sloping_site
# Format: docs/scenario-format.md ("bathymetry").
name: sloping_site

water:
  sound_speed_mps: 1500
  # Soundings; the bottom is the least-squares plane through them.
  bathymetry:
    - {x_m: 0, y_m: 0, depth_m: 14}
    - {x_m: 100, y_m: 0, depth_m: 26}
    - {x_m: 0, y_m: 100, depth_m: 16}
    - {x_m: 100, y_m: 100, depth_m: 28}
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
