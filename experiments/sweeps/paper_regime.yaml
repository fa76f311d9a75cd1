# The paper's regime: an initial error at which PCL ICP fails as in Wu et al. 2026 (5 deg and
# 0.2 m per axis per sensor), the paper's four methods, 20 held-back seeds (100-119: no other
# study and no test uses them). Its table sits beside the paper's Table 3 in
# docs/registration.md; the converged flag's precision and recall on it are in docs/metrics.md.
name: paper_regime
experiment: default
overrides:
  pipeline: {methods: [icp, p2plane_icp, ndt, gicp], primary_method: gicp}
  initial_error: {rotation_sigma_deg: 5.0, translation_sigma_m: 0.2}
seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116, 117, 118, 119]
evaluation: [pose, point_to_plane]
