# NDT cell size: the paper gives none. How NDT's accuracy depends on it in both pairs, on tuning
# seeds 1000-1019 only (the tests and the reporting studies use seeds below 1000).
# The rule, fixed before the sweep was run: the cell with the most successes (the experiment's
# 0.5 deg / 5 cm) over both pairs; ties: the smaller mean of the two pairs' median rotation
# errors. The default experiment's `ndt_resolution_m` is that cell (docs/registration.md#ndt-cell-size).
name: ndt_resolution
experiment: default
seeds: [1000, 1001, 1002, 1003, 1004, 1005, 1006, 1007, 1008, 1009, 1010, 1011, 1012, 1013, 1014, 1015, 1016, 1017, 1018, 1019]
grid:
  pipeline.registration.ndt_resolution_m: [0.5, 1.0, 1.5, 2.0, 2.5, 3.0]
overrides:
  pipeline: {methods: [ndt], primary_method: ndt}
evaluation: [pose]
