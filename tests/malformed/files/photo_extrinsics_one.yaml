reference: {source: rig, extrinsics: missing_sensor.yaml}
