scene: {path: nowhere.ply}
