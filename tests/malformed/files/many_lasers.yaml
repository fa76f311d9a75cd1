pattern: spinning
density: sparse
elevations_from: {min_deg: -15, max_deg: 15, count: 100000000}
columns: 1800
period_s: 0.1
