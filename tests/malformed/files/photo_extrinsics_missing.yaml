reference: {source: rig, extrinsics: nowhere.yaml}
