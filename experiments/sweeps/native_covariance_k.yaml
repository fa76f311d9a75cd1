# gicp_native's covariance neighbourhood, the k nearest points: which k keeps a 16-beam ring's
# covariances from being lines? Tuning seeds 1000-1009 (never the test seeds < 1000), from the
# truth (initial error 0), so what moves the estimate is the objective's bias. docs/registration.md.
name: native_covariance_k
experiment: default
overrides:
  pipeline: {methods: [gicp_native], primary_method: gicp_native}
  initial_error: {rotation_sigma_deg: 0.0, translation_sigma_m: 0.0}   # start at the truth: the drift
seeds: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009]
grid:
  pipeline.registration.gicp_covariance_k: [10, 20, 30, 50]
