#'A small study cheÿÿÿùp]}
seeds: 4
grid:
  : [0.1, 0.2]
