# granary extrinsics
base_frame: base_link
sensors:
  front:
    parent_frame: base_link
    child_frame: front
    xyz_m: [0.7, -0.01, 1.0]
    quaternion_xyzw: [0, 0, 0.7071067811865476, 0.7071067811865476]
