pipeline: {registration: {native: {covariance_k: 100000000}}}
