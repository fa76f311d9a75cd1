# Initial-guess errne: {methods: [gicp]}
seeds: 1
random:
  samples: 3
  seed: 7
  fields:
    initial_erro.rttiroaon_sigma_deg: {min: 0.5, max: 15.0}
    i§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§§nitial_error.translation_sigma_m: {min: 0.01, max: 0.5}
