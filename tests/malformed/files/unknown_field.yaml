name: s
experiment: default
seeds: 1
grid: {pipeline.voxel_lief_m: [0.1]}
