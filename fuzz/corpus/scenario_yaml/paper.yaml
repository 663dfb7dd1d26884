# The seed paper's acoustic simulation scenario ("Acoustic Simulation
# Scenario" and Figures 4 to 7). Format: docs/scenario-format.md.
# Compiled into lblcheck: `--scenario paper` works from any folder.
name: paper

# 20 m flat bottom, constant 1535 m/s.
water: {depth_m: 20, sound_speed_mps: 1535}
# Pressure-release surface (180-degree phase change), rigid bottom (none):
# at mid-water this makes odd-bounce pairs cancel and even pairs double.
surface_reflection: -1
bottom_reflection: 1

# A 100 x 100 m square, a beacon at each corner, numbered counter-clockwise
# from the lower-left, all at mid-water.
beacons:
  - {id: B1, x_m: 0, y_m: 0, z_m: 10}
  - {id: B2, x_m: 100, y_m: 0, z_m: 10}
  - {id: B3, x_m: 100, y_m: 100, z_m: 10}
  - {id: B4, x_m: 0, y_m: 100, z_m: 10}

# The paper assumes reciprocity and gives no transponder delay.
turnaround_s: 0

# 12 kHz tone, 0.01 s window with three-cycle Hann ramps, normalised (Q R = 1).
# 192 kHz sampling is ours (16 samples per carrier cycle); trigger times are
# refined below one sample, so the rate only sets the plots' resolution.
signal:
  frequency_hz: 12000
  duration_s: 0.01
  ramp_cycles: 3
  sample_rate_hz: 192000
  source_level: 1
  receiver_sensitivity: 1

# 80 receivers "spread uniformly" over the square, numbered column-wise from
# the lower-left (Figure 5). The paper does not give the exact layout; we use
# a cell-centred 10 x 8 grid (x = 5, 15, ..., 95; y = 6.25, 18.75, ..., 93.75)
# so that no receiver sits on a beacon, where the range (and 1/S) is zero.
receiver_grid:
  x0_m: 0
  y0_m: 0
  x1_m: 100
  y1_m: 100
  nx: 10
  ny: 8
  depth_m: 10
  cell_centred: true

# The paper's three trigger levels (volts, with Q R = 1).
trigger_levels: [0.005, 0.01, 0.013]
max_bounces: 10

# Gaussian Ray Tracing weight W(q) = C exp(-a q^2), C = 0.2841, a = 2930 [13].
# ray_spacing_deg 0 = derived from C and a; the fan and amplitude cut-off are ours.
grt:
  c: 0.2841
  a: 2930
  ray_spacing_deg: 0
  fan: uniform
  min_amplitude_fraction: 1e-6

# HIL lawnmower mission (Figures 8 to 10): lanes over x 10..90, 10 m apart,
# 1.5 m/s at 10 m depth, one LBL ping every 2 s. Turn rate and speed limits
# are ours (the paper does not give the vehicle's).
mission:
  x0_m: 10
  y0_m: 10
  x1_m: 90
  y1_m: 90
  lane_spacing_m: 10
  speed_mps: 1.5
  depth_m: 10
  ping_interval_s: 2
  max_turn_rate_dps: 10
  max_speed_mps: 2.5
