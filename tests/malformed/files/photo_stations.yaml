reference: {source: rig, stations: [[1, 2, 0]]}
