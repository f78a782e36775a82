# expect: bad/unknown_top_key.yaml:2: simulaton: unknown key 'simulaton' (did you mean 'simulation'?)
simulaton: {horizon: 5}
