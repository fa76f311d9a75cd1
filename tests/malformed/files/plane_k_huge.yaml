evaluation: {plane_k: 1000000000}
