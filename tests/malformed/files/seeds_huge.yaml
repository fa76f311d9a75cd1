name: s
experiment: default
seeds: 1000000000
