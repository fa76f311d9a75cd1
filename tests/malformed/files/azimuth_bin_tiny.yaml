pipeline: {overlap: {azimuth_bin_deg: 1.0e-9}}
