preset: drone
