pipeline: {registration: {ndt_resolution_m: 1.0e-5}}
