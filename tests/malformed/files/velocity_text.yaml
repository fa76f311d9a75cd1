robot: {velocity_mps: fast}
