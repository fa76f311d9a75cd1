# Initial-guess error: how bad may the mechanical measurement be? The rotation sigma per axis from
# 0.5 to 15 deg (translation at the default 5 cm), gicp_native (the default of studies of the
# built-in experiment). initial_error_random.yaml samples
# rotation and translation (1-50 cm) together.
name: initial_error
experiment: default
seeds: 3
grid:
  initial_error.rotation_sigma_deg: [0.5, 1.0, 2.0, 4.0, 8.0, 15.0]
