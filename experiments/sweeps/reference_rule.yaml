# The reference rule (issue 16, item 7): the four-LiDAR rig, whose overlap graph has a cycle,
# registered with reference: auto (by overlap, the paper's finding) and by-density, the paper's
# four methods, 20 held-back seeds (400-419: no other study, no tuning and no test uses them).
# `granary summarize` writes rig.md: every sensor's error against truth in one common frame.
# Its table is in docs/registration.md#reference-choice.
name: reference_rule
experiment: ../four_lidar.yaml
grid:
  pipeline.reference: [auto, by-density]
seeds: [400, 401, 402, 403, 404, 405, 406, 407, 408, 409, 410, 411, 412, 413, 414, 415, 416, 417, 418, 419]
evaluation: [pose]
