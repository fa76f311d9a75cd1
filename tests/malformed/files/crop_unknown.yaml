pipeline: {crop_boxes: {nobody: {min_m: [0, 0, 0], max_m: [1, 1, 1]}}}
