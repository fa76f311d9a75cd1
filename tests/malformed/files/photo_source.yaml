reference: {source: lidar}
