# The imagery network's reference: the survey scan against the LiDAR rig's merged scans at the
# truth, close range, on the held-back seeds of docs/photo.md ("The LiDAR rig as the reference").
name: photo_reference
photo: close-range
seeds: [680, 681, 682, 683, 684, 685, 686, 687, 688, 689, 690, 691]
grid:
  reference.source: [scanner, rig]
