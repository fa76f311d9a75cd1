sensors:
  - {name: top, model: vlp16, xyz_m: [0, 0, 1.9], rpy_deg: [0, 0, 0], physics: {beam_divergence_deg: 0.3, divergence_subrays: 100000000}}
  - {name: front, model: livox_mid70, xyz_m: [0.7, 0, 1], rpy_deg: [0, 5, 0]}
