# expect: bad/name_not_utf8.yaml:2: name: expected printable UTF-8 text without control characters
name: gridr_×ma
