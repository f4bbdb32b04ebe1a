# expect: 2:10: cannot read graph file
include: no_such_base.yaml
blocks:
  src: {type: basic.sine}
