pipeline: {registration: {convergence: {max_refine_rotation_deg: 0}}}
