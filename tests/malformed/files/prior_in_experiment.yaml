pipeline: {registration: {convergence: {prior_rotation_sigma_deg: 2}}}
