name: small
seed: 7
scene: {preset: silo}
sensors:
  - {name: top, model: vlp16, xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}
  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0], azimuth_window_deg: [-90, 90]}
pipeline: {methods: [icp, gicp], voxel_leaf_m: 0.2}
