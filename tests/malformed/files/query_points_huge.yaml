evaluation: {map_max_query_points: 2000000000}
