name: s
experiment: default
seeds: 0
