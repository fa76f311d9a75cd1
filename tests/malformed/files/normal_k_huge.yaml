pipeline: {registration: {normal_k: 1000000000}}
