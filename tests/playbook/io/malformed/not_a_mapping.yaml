# expect: 3:1: expected a mapping with format, name
# schema: reject
- format: 1
- name: A list
