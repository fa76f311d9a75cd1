name: s
experiment: default
seeds: 1
random: {samples: 1000000000, seed: 1, fields: {pipeline.voxel_leaf_m: {min: 0.1, max: 0.2}}}
