scene: {path: site.ply, unit: 0.001, up_axis: y}
robot: {xyz_m: [1, 2, 0], velocity_mps: [0.5, 0, 0], yaw_rate_deg_s: 3, deskew: true}
