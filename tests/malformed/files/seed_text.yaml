seed: abc
