initial_error: {rotation_sigma_deg: -1}
