# expect: bad/empty.yaml: the scenario file is empty
