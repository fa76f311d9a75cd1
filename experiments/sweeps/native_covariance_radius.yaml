# gicp_native's covariance neighbourhood by radius (at least the 10 nearest points): a ball
# reaches the rings above and below where the k nearest stay on one ring. Tuning seeds
# 1000-1009, as native_covariance_k.yaml. docs/registration.md.
name: native_covariance_radius
experiment: default
overrides:
  pipeline:
    methods: [gicp_native]
    primary_method: gicp_native
    registration: {gicp_covariance_k: 10, native: {neighbourhood: radius}}
  initial_error: {rotation_sigma_deg: 0.0, translation_sigma_m: 0.0}   # start at the truth: the drift
seeds: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009]
grid:
  pipeline.registration.native.covariance_radius_m: [0.5, 1.0, 1.5]
