# A four-LiDAR rig in which the reference rule matters (issue 16, item 7): the default rig plus a
# second dense LiDAR, `side`, turned 30 deg to the left. `side` overlaps `front` and `top`, so
# the overlap graph has a cycle (top - front - side), and `rear` overlaps `top` alone.
#   reference: auto        -> `top` (it overlaps three others): a star, every sensor one pair
#                             from `top`;
#   reference: by-density  -> `front` (the densest cloud): top -> front, side -> front, and
#                             rear -> top -> front.
# The reference-rule study runs both (experiments/sweeps/reference_rule.yaml,
# docs/registration.md#reference-choice). Every field not given here is the default's.
name: four_lidar

sensors:
  - name: top                  # sparse 360-degree 16-beam LiDAR on top: overlaps every other
    model: vlp16
    xyz_m: [0.0, 0.0, 1.9]
    rpy_deg: [0.0, 0.0, 0.0]
  - name: front                # dense forward LiDAR (Livox Mid-70 rosette), pitched 5 deg down
    model: livox_mid70
    xyz_m: [0.7, 0.0, 1.0]
    rpy_deg: [0.0, 5.0, 0.0]
  - name: side                 # a second dense LiDAR (Livox Avia) at the front-left corner,
    model: livox_avia          # turned 30 deg left: shares about half of front's field
    xyz_m: [0.6, 0.4, 1.1]
    rpy_deg: [0.0, 5.0, 30.0]
  - name: rear                 # sparse rear 16-beam LiDAR, facing backwards
    model: vlp16
    xyz_m: [-0.7, 0.0, 1.2]
    rpy_deg: [0.0, 0.0, 180.0]
    azimuth_window_deg: [-110.0, 110.0]

pipeline:
  reference: auto
  methods: [icp, p2plane_icp, ndt, gicp]   # the paper's four (PCL)
  primary_method: gicp
  crop: auto                   # every pair's overlap from the clouds: the pairs differ by rule,
                               # and a box is keyed by one sensor only
