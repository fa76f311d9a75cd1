base_frame: base_link
sensors:
  top: {xyz_m: [0, 1.9], rpy_deg: [0, 0, 0]}
  front: {xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}
