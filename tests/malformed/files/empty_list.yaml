sensors: []
