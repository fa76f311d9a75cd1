# Voxel size: how the downsampling leaf changes accuracy and time (gicp_native, the default of
# studies of the built-in experiment; name pipeline.methods in overrides for others).
name: voxel
experiment: default
seeds: 3
grid:
  pipeline.voxel_leaf_m: [0.02, 0.05, 0.1, 0.2, 0.3, 0.5]
