base_frame: base_footprint
sensors:
  top: {xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}
  rear: {xyz_m: [-0.7, 0, 1.2], rpy_deg: [0, 0, 180], quaternion_xyzw: [0, 0, 1, 0]}
