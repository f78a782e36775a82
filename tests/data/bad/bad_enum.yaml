# expect: bad/bad_enum.yaml:2: model.variant: unknown value 'literal' (expected one of corrected, seed_literal)
model: {variant: literal}
