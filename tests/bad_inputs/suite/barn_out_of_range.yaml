# bad: BARN has worlds 0..299
name: barn-range
scenes:
  - { barn: 300 }
avoiders: [straight]
