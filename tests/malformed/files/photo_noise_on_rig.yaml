reference: {source: rig, range_noise_m: 0.01}
