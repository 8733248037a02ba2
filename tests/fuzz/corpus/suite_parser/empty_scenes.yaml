name: x
scenes: []
avoiders:
  - {id: "a|b", type: straight}
