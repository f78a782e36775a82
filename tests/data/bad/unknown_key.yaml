# expect: bad/unknown_key.yaml:3: plant.m_2: unknown key 'm_2' (did you mean 'm2'?)
plant:
  m_2: 1.8
