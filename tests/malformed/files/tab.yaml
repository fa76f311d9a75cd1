pipeline:
	voxel_leaf_m: 0.1
