# granary's default experiment: a rig modelled on Wu et al. 2026 (Sensors 26, 3447) in a simulated
# flat grain warehouse (granary's models, mounts and scene, not the paper's measured ones). `granary run` with no file runs exactly this file (it is compiled in).
# Copy it, edit it, and run `granary run my.yaml`. Every field is optional: an omitted field
# takes the value shown here. Units: metres and degrees, as the field names say.
name: default
seed: 1                        # trial seed: initial-extrinsic perturbation and range noise

scene:                         # world frame: x along the hall, y across, z up, 0 = grain level
  preset: warehouse-equipment  # a 48 x 24 m flat grain warehouse in service (docs/scenes.md);
                               # fields given here override the preset's, e.g. length_m: 60.0,
                               # or `path: site.ply` (+ labels, unit, up_axis) for a mesh of one's own

robot:                         # T_world_base: the robot's base frame in the hall
  # xyz_m: [6.0, -2.0, 0.0]     # default: the scene's robot_xyz_m (every preset has one; this is
                               # warehouse-equipment's), so `scene: {preset: silo}` alone works
  rpy_deg: [0.0, 0.0, 0.0]
  velocity_mps: [0.0, 0.0, 0.0]  # constant twist during the sweeps (base frame): motion distortion
  yaw_rate_deg_s: 0.0
  deskew: false                # remove the known motion from each scan before registering

sensors:                       # true T_base_sensor; base frame REP-103 (x forward, y left, z up)
  - name: top                  # sparse 360-degree LiDAR on top: overlaps both others
    model: vlp16
    xyz_m: [0.0, 0.0, 1.9]
    rpy_deg: [0.0, 0.0, 0.0]
  - name: front                # dense forward LiDAR (Livox Risley rosette), pitched 5 deg down
    model: livox_mid70         # a catalogue key (docs/sensors.md), or a model .yaml / pattern .csv path
    xyz_m: [0.7, 0.0, 1.0]
    rpy_deg: [0.0, 5.0, 0.0]
  - name: rear                 # sparse rear LiDAR, facing backwards
    model: vlp16
    xyz_m: [-0.7, 0.0, 1.2]
    rpy_deg: [0.0, 0.0, 180.0]
    azimuth_window_deg: [-110.0, 110.0]   # the robot body blocks the rest of its sweep
    # range_noise_sigma_m: 0.015         # overrides the model's range noise
    # physics: {dust_rate_per_m: 0.005, max_returns: 2}   # any physics field (docs/sensors.md)

initial_error:                 # the "mechanical measurement": truth perturbed in the sensor frame,
  rotation_sigma_deg: 2.0      # per axis (rotation vector)
  translation_sigma_m: 0.05    # per axis

pipeline:                      # defaults: the paper's parameter table
  reference: auto              # the star's centre: auto (the sensor overlapping the most others),
                               # by-density, or a sensor's name (docs/registration.md#reference-choice)
  methods: [icp, p2plane_icp, ndt, gicp, gicp_native, p2plane_native]   # the paper's four (PCL),
                               # then the native engine's GICP and point-to-plane ICP (docs/registration.md)
  primary_method: gicp         # the method whose estimate goes to extrinsics_est.yaml
  voxel_leaf_m: 0.1
  min_points: 100              # per cloud of a pair after crop and downsampling, else an error
  min_overlap_ratio: 0.05      # pairs overlapping less are not registered to each other; a sensor
                               # that does not overlap the reference goes through an intermediate
  overlap:                     # each sensor's footprint, learnt from its own cloud (crop: auto)
    azimuth_bin_deg: 1.0
    angular_margin_deg: 5.0    # slack for the coarse extrinsic's error and the gaps between rings
    range_margin_m: 0.5
  crop: boxes                  # boxes (the paper's, below), auto (each cloud's points inside the
                               # other sensor's footprint) or none
  crop_boxes:                  # overlap region of each source sensor's pair, in the base frame;
                               # a file with its own sensors gets none unless it lists them
    front: {min_m: [4.0, -20.0, -1.0], max_m: [20.0, 20.0, 5.0]}
    rear: {min_m: [-20.0, 0.0, -1.0], max_m: [-0.5, 20.0, 5.0]}
  registration:
    max_correspondence_distance_m: 1.5
    max_iterations: 50
    transformation_epsilon: 1.0e-10
    euclidean_fitness_epsilon: 0.01
    reciprocal_correspondences: true   # ICP and point-to-plane ICP
    normal_k: 30                       # normals for point-to-plane ICP
    gicp_covariance_k: 30              # GICP covariance neighbourhood (the paper's k)
    ndt_resolution_m: 1.5              # NDT cell, chosen on tuning seeds 1000-1019 (docs/registration.md)
    ndt_step_size_m: 0.1
    min_inlier_ratio: 0.3              # a result with fewer inliers is reported not converged
    native:                            # gicp_native and p2plane_native only (docs/registration.md)
      covariance_k: 50                 # gicp_native's own covariance k, grown until a neighbourhood
      neighbourhood: spanning          # spans 5 cm across (more than one ring's range noise), with
      covariance_min_span_m: 0.05      # a Cauchy kernel: chosen on tuning seeds 1000-1009 for the
      kernel: cauchy                   # smallest drift from the truth (docs/registration.md)
      kernel_width: 1.0

evaluation:
  plane_k: 30                  # neighbours of the local plane of the point-to-plane error (paper)
  max_neighbor_distance_m: 1.5 # source points farther from the target are not scored
  min_planar_spread: 0.01      # neighbourhoods flatter than a line (one scan ring) are not scored
  plane_ransac_distance_m: 0.05  # planar consistency: RANSAC inlier band (docs/metrics.md)
  plane_min_points: 50         # a representative plane needs this many inliers in each cloud
  map_radius_m: 0.3            # MME / MPV neighbourhood radius
  map_voxel_leaf_m: 0.1        # equal-density downsampling of the merged map first
  map_max_query_points: 10000  # MME / MPV scored on an even subsample of this many map points
  bound_min_incidence_cos: 0.0   # accuracy bound: floor of |n . ray| in the normal noise (0: the simulator's model)
  degeneracy_ratio: 0.001      # information below this share of the strongest: a warning
