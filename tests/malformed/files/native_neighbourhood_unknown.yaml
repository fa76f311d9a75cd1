pipeline: {registration: {native: {neighbourhood: rings}}}
