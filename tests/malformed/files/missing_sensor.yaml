sensors:
  top: {xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}
