# Initial-guess error, sampled: 3 seeded random draws of the two sigmas, GICP only.
name: initial_error_random
experiment: default
overrides:
  pipeline: {methods: [gicp]}
seeds: 1
random:
  samples: 3
  seed: 7
  fields:
    initial_error.rotation_sigma_deg: {min: 0.5, max: 15.0}
    initial_error.translation_sigma_m: {min: 0.01, max: 0.5}
