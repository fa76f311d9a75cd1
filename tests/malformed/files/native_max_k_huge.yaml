pipeline: {registration: {native: {neighbourhood: spanning, covariance_max_k: 100000000}}}
