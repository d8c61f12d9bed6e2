frame: map
regions:
  - name: counter_top
    category: CounterTop
    relation: on
    min: [0.0, 0.0, 0.0]
    max: [0.0, 0.0, 0.0]
