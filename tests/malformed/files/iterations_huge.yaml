pipeline: {registration: {max_iterations: 2000000000}}
