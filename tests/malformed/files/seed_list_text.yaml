name: s
experiment: default
seeds: [1, two]
