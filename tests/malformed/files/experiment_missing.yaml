name: s
experiment: nowhere.yaml
seeds: 1
