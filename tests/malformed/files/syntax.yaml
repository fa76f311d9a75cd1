pipeline: {methods: [icp
