scene: 3
