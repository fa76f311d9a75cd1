sensors:
  - {name: top, model: long_livox.yaml, xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0]}
  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}
