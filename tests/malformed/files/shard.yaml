name: s
experiment: default
seeds: 1
