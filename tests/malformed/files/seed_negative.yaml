seed: -1
