scene: {preset: warehouse-empty, length_m: 1.0e7}
