# A small study checked by scripts/test: GICP over two voxel sizes, two seeds each (4 trials).
name: smoke
experiment: default
overrides:
  pipeline: {methods: [gicp]}
seeds: 2
grid:
  pipeline.voxel_leaf_m: [0.1, 0.2]
