sensors: 3
