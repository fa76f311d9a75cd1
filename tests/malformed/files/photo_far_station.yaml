reference: {source: rig, stations: [[1.0e30, 2, 0, 0]]}
