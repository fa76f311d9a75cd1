evaluation: {map_radius_m: 1.0e6}
