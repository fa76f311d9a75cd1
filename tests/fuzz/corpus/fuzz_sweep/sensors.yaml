# Sensor models: the top LiDAR swapped between the sparse 16-beam models, every method.
name: sensors
experiment: default
seeds: 5
grid:
  sensors.0.model: [vlp16, rs16]
