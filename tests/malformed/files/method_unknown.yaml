pipeline: {methods: [icp, sift]}
