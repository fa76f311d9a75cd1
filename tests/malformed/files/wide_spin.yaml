pattern: spinning
density: sparse
elevations_from: {min_deg: -15, max_deg: 15, count: 16}
columns: 2000000000
period_s: 0.1
