pipeline: {voxel_leaf_m: 1.0e-6}
